"""The section *Ablations of the differences* (issue 17): every statement the study differs from,
judged again on variants of the study, each flown with one model choice changed
(DIR/ablation/<name>/, scripts/ablation.sh), and on the analytic variants computed from the
study itself."""
import json
import os

from .claims import Evaluator
from .claims.base import COUNT_TOL, PROB_TOL, REL_TOL
from .data import Study, planner_key
from .formatting import md_table, setting_text

ABLATION_DIR = "ablation"     # DIR/ablation/<name>/: one variant study and its variant.json (scripts/ablation.sh)
GRID_KEYS = ("seed", "preset", "planners", "uavs", "fields", "scenarios")   # what a variant shares with the main study


class OverUavs(Study):
    """The main study with the deviation ratio taken over its UAVs: `values` of
    `deviation_ratio_mean` gives uavs.csv's ratio of every UAV that completed, not each run's mean."""

    def __init__(self, base):
        self.__dict__.update(base.__dict__)

    def values(self, metric, field, uavs, planner, drop_nan=True):
        if metric == "deviation_ratio_mean":
            return self.uav_deviation(field, uavs, planner)
        return super().values(metric, field, uavs, planner, drop_nan)


# variants computed from the main study itself: (name, hypothesis, what stands in the --set column, view)
ANALYTIC_VARIANTS = [
    ("over-uavs",
     "The deviation-ratio CDFs (Fig. 4.2, 4.5), their 99th percentiles and the maxima of Fig. 4.9 are "
     "over every UAV of the 100 runs (4.1 a defines the ratio for one UAV's path), not over each run's mean.",
     "analytic: uavs.csv's ratio of each UAV that completed", OverUavs),
]


GAP_TOL = {"prob": PROB_TOL, "rel": REL_TOL, "count": COUNT_TOL, "cdf": PROB_TOL}   # a move smaller is noise


def gap_num(gap):
    kind, g = gap
    if kind == "rel":
        return f"{g:+.0%}"
    if kind == "count":
        return f"{g:+.0f} UAV" + ("" if abs(round(g)) == 1 else "s")
    return f"{g:+.2f}"


def gap_text(a, b=None):
    """How far a verdict is from the thesis ("off by 65%"), or how a variant moved it ("off by 65% → 56%")."""
    label = "aggressive − conservative CDF" if a[0] == "cdf" else "off by"
    return f"{label} {gap_num(a)}" + (f" → {gap_num(b)}" if b is not None else "")


def measured(v):
    return v.ours + (f" (difference {v.diff})" if v.diff else "")


def read_variants(study):
    """The variant studies of DIR/ablation/*/ (in folder order), then the analytic variants.

    Returns (variants, problems), or (None, []) when DIR/ablation holds no variant.json at all.
    Each variant is a dict: name, hypothesis, sets (the --set text), folder, study. `problems` are
    the lines for folders left out (no or a malformed variant.json, a study that cannot be read)
    and for variants that can be read but are unfinished or flew another grid."""
    root = os.path.join(study.dir, ABLATION_DIR)
    folders = sorted(n for n in os.listdir(root) if os.path.isdir(os.path.join(root, n))) if os.path.isdir(root) else []
    if not any(os.path.exists(os.path.join(root, n, "variant.json")) for n in folders):
        return None, []
    variants, problems = [], []
    for name in folders:
        vd, rel = os.path.join(root, name), f"{ABLATION_DIR}/{name}"
        path = os.path.join(vd, "variant.json")
        if not os.path.exists(path):
            problems.append(f"`{rel}/` has no variant.json: left out.")
            continue
        try:
            with open(path, encoding="utf-8") as f:
                spec = json.load(f)
            if not isinstance(spec, dict):
                raise ValueError("the top level must be an object")
            sets = spec.get("sets", [])
            if not isinstance(sets, list) or not all(isinstance(x, str) for x in sets):
                raise ValueError("`sets` must be a list of strings")
            hyp = spec.get("hypothesis", "")
            if not isinstance(hyp, str):
                raise ValueError("`hypothesis` must be a string")
        except (OSError, ValueError) as e:
            problems.append(f"`{rel}/variant.json` could not be read ({str(e).replace(vd + os.sep, '')}): left out.")
            continue
        vname = str(spec.get("name") or name)
        try:
            vs = Study(vd)
        except Exception as e:  # noqa: BLE001 -- a broken variant must not stop the main report
            why = str(e).replace(vd + os.sep, "")
            problems.append(f"`{vname}` (`{rel}/`): its study could not be read ({why}): left out; "
                            f"`scripts/ablation.sh DIR {name}` flies it (again).")
            continue
        problems += [f"`{vname}`: {w}" for w in vs.warnings]
        ms = study.settings
        other = [k for k in GRID_KEYS if k in ms and vs.settings.get(k) != ms[k]]
        if other:
            problems.append(f"`{vname}` flew another grid than the main study ("
                            + "; ".join(f"{k} {setting_text(vs.settings.get(k))} vs {setting_text(ms[k])}" for k in other)
                            + "); its verdicts are given all the same.")
        # every parameter but those of its --set as the main study ran it (else it is stale)
        if "params" in ms and "params" in vs.settings:
            mp = {**(ms.get("params") or {}), **(ms.get("planner_params") or {})}
            vp = {**(vs.settings.get("params") or {}), **(vs.settings.get("planner_params") or {})}
            own = {x.split("=", 1)[0] for x in sets}
            own |= {planner_key(k) for k in own}  # a variant's --set may use a bare A* key
            stale = [k for k in sorted(set(mp) | set(vp)) if k not in own and str(mp.get(k)) != str(vp.get(k))]
            if stale:
                problems.append(f"`{vname}` ran with other parameters than the main study and its --set ("
                                + "; ".join(f"`{k}` {vp.get(k, 'unset')} vs {mp.get(k, 'unset')}" for k in stale)
                                + "): a variant flown before the main study changed? Its verdicts are given all the same.")
        variants.append(dict(name=vname, hypothesis=hyp or "(variant.json gives none)",
                             sets=" ".join(f"`--set {x}`" for x in sets) or "(no --set)",
                             folder=f"`{rel}/`, {vs.n_runs} runs", study=vs))
    for name, hyp, sets, view in ANALYTIC_VARIANTS:
        variants.append(dict(name=name, hypothesis=hyp, sets=sets, folder="the main study's runs",
                             study=view(study)))
    return variants, problems


def ablation_result(main, var):
    """(kind, text) of a statement that differs in the main study, under a variant. kind is
    matches; crosses (the variant is off on the other side of the thesis's value); closer or
    farther (by more than the rule's tolerance); about (moved less than that); same (no change
    at the precision shown); differs (no distance to compare); or none (not evaluated)."""
    if var.status == "MATCHES":
        return "matches", "**matches**"
    if var.status != "DIFFERS":
        return "none", f"cannot say: {var.note}"
    if main.gap is None or var.gap is None or main.gap[0] != var.gap[0]:
        return "differs", "still differs"
    kind, m, x = main.gap[0], main.gap[1], var.gap[1]
    if gap_num(main.gap) == gap_num(var.gap):
        return "same", f"still differs, no change ({gap_text(main.gap)})"
    if kind != "cdf" and m * x < 0:
        return "crosses", f"still differs, on the other side ({gap_text(main.gap, var.gap)})"
    moved = abs(m) - abs(x)
    if abs(moved) <= GAP_TOL[kind]:
        return "about", f"still differs, about the same ({gap_text(main.gap, var.gap)})"
    kind = "closer" if moved > 0 else "farther"
    return kind, f"still differs, {kind} ({gap_text(main.gap, var.gap)})"


def ablation_section(study, results):
    """The section "Ablations of the differences", or [] when DIR/ablation holds no variant.
    Every statement that differs in the main study is evaluated, by the same Evaluator, on each
    variant's study; returns (lines, {claim id: conclusion kind}) for the log."""
    variants, problems = read_variants(study)
    if variants is None:
        return [], {}
    L = ["### Ablations of the differences", "",
         "Each variant flies the main study's grid (the same seed, scenarios, fields, UAV counts and "
         "planners) with one model choice changed (`scripts/ablation.sh`; `over-uavs` is computed "
         "from the main study's own UAV rows). Every statement that differs above is evaluated on "
         "each variant by the same rules. Result: **matches** when the variant's verdict matches. "
         "Else it still differs, and its distance from the thesis (\"off by\": probabilities "
         "absolute, quantiles, maxima and ratios relative, the worst run in UAVs; for the order at "
         "200 conflicts, the aggressive CDF minus the conservative one, which matches once below 0) "
         "is compared with the main study's: **closer** or **farther** when it moved by more than "
         "the statement's tolerance, **about the same** when by less, **no change** when not at "
         "the precision shown, and **on the other side** when the variant went past the thesis's "
         "value. A variant that makes a "
         "statement match explains it only if the model choice is what the thesis did, and a 99th "
         "percentile or maximum of 100 runs rests on one or two of them, so a variant can move it "
         "within the tolerance by chance; what each variant does to the statements that matched is "
         "listed after the conclusions.", ""]
    if not variants:
        L += ["No variant could be read:", ""] + [f"- {p}" for p in problems] + [""]
        return L, {}
    ev_main = {c.get("id"): v for c, v in results}
    for var in variants:
        ev = Evaluator(var["study"])
        var["verdicts"] = {c.get("id"): ev.evaluate(c) for c, _ in results}
    diffs = [(c, v) for c, v in results if v.status == "DIFFERS"]
    rows, outcome, conclusions = [], {}, []
    for c, mv in diffs:
        cid = c.get("id", "?")
        found = {}
        for var in variants:
            vv = var["verdicts"][cid]
            kind, text = ablation_result(mv, vv)
            found.setdefault(kind, []).append((var["name"], vv))
            rows.append((f"`{cid}`", mv.thesis, measured(mv), var["hypothesis"],
                         f"`{var['name']}`: {var['sets']}", measured(vv), text))
        moves = lambda k: ", ".join(f"`{n}` ({gap_text(mv.gap, vv.gap)})" for n, vv in found[k])  # noqa: E731
        if found.get("matches"):
            outcome[cid] = "explained"
            line = "explained by " + ", ".join(f"`{n}`" for n, _ in found["matches"]) + "."
        elif found.get("closer") or found.get("crosses"):
            outcome[cid] = "partly"
            parts = ([f"moves closer with {moves('closer')}"] if found.get("closer") else []) + (
                [f"goes past the thesis's value with {moves('crosses')}, so a weaker form of it may match"]
                if found.get("crosses") else [])
            line = "partly: " + "; ".join(parts) + "; no variant tried makes it match."
        else:
            outcome[cid] = "unexplained"
            line = "unexplained: no variant tried moves it to match"
            line += (" or closer by more than the tolerance." if any(found.get(k) for k in ("about", "farther", "same"))
                     else ".")
        if mv.gap and mv.gap[0] != "cdf" and abs(mv.gap[1]) <= 2 * GAP_TOL[mv.gap[0]]:
            tol = gap_num((mv.gap[0], GAP_TOL[mv.gap[0]])).lstrip("+")
            line += (f" The main study is off by {gap_num(mv.gap)} against a tolerance of ±{tol}, "
                     "so a small move, noise included, takes it across.")
        conclusions.append(f"- `{cid}`: {line}")
    if diffs:
        L += [md_table(["statement", "thesis", "this study", "hypothesis", "variant", "the variant measures", "result"],
                       rows), "", "Per statement:", ""] + conclusions + [""]
    else:
        L += ["The main study differs from no statement of the thesis, so there is nothing to explain.", ""]
    L += ["Variants, and the statements that match in the main study but not under the variant:", ""]
    for var in variants:
        broken = [cid for cid, mv in ev_main.items()
                  if mv.status == "MATCHES" and var["verdicts"][cid].status != "MATCHES"]
        fixed = [cid for cid, mv in ev_main.items()
                 if mv.status == "DIFFERS" and var["verdicts"][cid].status == "MATCHES"]
        L.append(f"- `{var['name']}` ({var['folder']}; {var['sets']}): makes "
                 + (", ".join(f"`{x}`" for x in fixed) or "no differing statement") + " match; "
                 + ("no longer matches: " + ", ".join(f"`{x}`" for x in broken) if broken
                    else "every statement that matched still matches") + ".")
    L.append("")
    if problems:
        L += ["Variants missing, unreadable or incomplete:", ""] + [f"- {p}" for p in problems] + [""]
    return L, outcome
