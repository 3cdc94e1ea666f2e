"""The section *Thesis statements*: each statement of thesis-figures.json beside what the study
measured, judged by the rules of `claims`, and the discussion written from the verdicts."""
import json
import math
import os

from .claims import Evaluator, as_list
from .claims.base import COUNT_TOL, PROB_TOL, REL_TOL
from .formatting import ffield, fnum, md_table
from .planners import BASELINE, HEURISTIC_PLANNER


def find_claims(arg, d):
    if arg:
        return arg
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))   # report/
    cands = [os.environ.get("UAVCA_THESIS_FIGURES", ""),
             os.path.join(here, "..", "..", "shared", "reference", "thesis-figures.json"),
             os.path.join(here, "..", "reference", "thesis-figures.json"),
             os.path.join(os.getcwd(), "..", "shared", "reference", "thesis-figures.json"),
             os.path.join(d, "thesis-figures.json")]
    for c in cands:
        if c and os.path.isfile(c):
            return os.path.normpath(c)
    return None


THESIS_RUNS = 100   # the thesis's plots rest on 100 runs per configuration (its section 4.1)


def runs_behind(study, claim):
    """The fewest runs of any configuration a statement reads (its field, planners and UAV
    counts, or all of the study's where it names none); None where the study has none of them."""
    heuristic = claim.get("heuristic")
    planners = [HEURISTIC_PLANNER[heuristic]] if heuristic in HEURISTIC_PLANNER else \
        [p for p in HEURISTIC_PLANNER.values() if p in study.planners]
    fields = [claim["field_m"]] if claim.get("field_m") is not None else list(study.fields)
    counts = as_list(claim["uavs"]) if claim.get("uavs") is not None else list(study.counts)
    sizes = [len(study.runs(f, n, p)) for f in fields for n in counts for p in planners
             if p in study.planners]
    sizes = [k for k in sizes if k > 0]
    return min(sizes) if sizes else None


def claims_section(study, claims_path):
    L = ["## Thesis statements", ""]
    if not claims_path:
        return L + ["The thesis's reference figures (`thesis-figures.json`) were not found "
                    "(give them with `--claims FILE`), so no statement is compared.", ""], []
    try:
        with open(claims_path, encoding="utf-8") as f:
            ref = json.load(f)
        claims = ref["claims"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        return L + [f"The reference file `{claims_path}` could not be read ({e}); no statement is compared.", ""], []
    L += [f"Each statement of `{os.path.basename(claims_path)}` (the values the thesis's text states; "
          "its figures are plots) beside what this study measured. Heuristic names map to planners: "
          + ", ".join(f"{h} → `{p}`" for h, p in HEURISTIC_PLANNER.items()) + ". "
          "\"Crashes\" are crashed UAVs per run (the thesis removes every UAV of a crash); the "
          "deviation ratio of a run is the mean over its UAVs that completed.", "",
          "Rules: probabilities (fraction of runs with value ≤ x) match within "
          f"±{PROB_TOL} absolute; quantiles, maxima and ratios within ±{REL_TOL:.0%} relative; "
          f"counts of UAVs within ±{COUNT_TOL}. Quantiles are nearest-rank (the least value v with "
          "P(X ≤ v) ≥ q, as read off a CDF). An order (A > B) compares means; \"similar\" is "
          f"within {REL_TOL:.0%} relative or a paired bootstrap interval of the difference that includes 0. "
          "A statement with no heuristic is checked for both. The column `none` gives the same "
          "statistic for straight flight.", ""]
    ev = Evaluator(study)
    rows, results = [], []
    thin = 0
    for c in claims:
        v = ev.evaluate(c)
        behind = runs_behind(study, c)
        note = v.note
        if behind is not None and behind < THESIS_RUNS and v.status in ("MATCHES", "DIFFERS"):
            thin += 1
            note = (f"**from {behind} runs per configuration, not the thesis's {THESIS_RUNS}**"
                    + (f"; {note}" if note else ""))
        conf = []
        if c.get("field_m") is not None:
            conf.append(f"{ffield(c['field_m'])} m")
        if c.get("heuristic"):
            conf.append(c["heuristic"])
        if c.get("uavs") is not None:
            conf.append(f"{', '.join(str(x) for x in as_list(c['uavs']))} UAVs")
        fig = c.get("figure") or (f"sec. {c['section']}" if c.get("section") else "")
        status = {"MATCHES": "**MATCHES**", "DIFFERS": "**DIFFERS**"}.get(v.status, v.status)
        rows.append((f"`{c.get('id', '?')}`", fig, ", ".join(conf) or "—", v.thesis, v.ours,
                     v.baseline or "—", status, note))
        results.append((c, v))
    if thin:
        L += [f"**{thin} of the verdicts below rest on fewer runs per configuration than the "
              f"thesis's {THESIS_RUNS}** (an unfinished study, or a smaller grid): each says how "
              "many, and it is weaker evidence by as much.", ""]
    L += [md_table(["id", "fig.", "configuration", "thesis", "this study", "`none`", "verdict", "rule / note"], rows), ""]
    return L, results


def discussion(study, results, worse, better, stats):
    L = ["### Discussion", ""]
    if results:
        nm = sum(1 for _, v in results if v.status == "MATCHES")
        nd = sum(1 for _, v in results if v.status == "DIFFERS")
        nn = len(results) - nm - nd
        L.append(f"Of the thesis's {len(results)} statements, {nm} match this study, {nd} differ and "
                 f"{nn} could not be evaluated mechanically.")
        diffs = [(c, v) for c, v in results if v.status == "DIFFERS"]
        if diffs:
            L.append("")
            L.append("Where they differ:")
            L.append("")
            for c, v in diffs:
                line = (f"- `{c['id']}` (Fig. {c.get('figure', '?')}): the thesis states {v.thesis}; "
                        f"this study measures {v.ours}" + (f" (difference {v.diff})" if v.diff else "") + ".")
                if v.nums and math.isfinite(v.nums[3]) and v.nums[4] in ("conflicts", "crashed_uavs", "survivors"):
                    # conflicts and crashes of straight flight measure how dense the scenarios are
                    kind, val, ours, b, _ = v.nums
                    bt = fnum(b, 0 if kind == "count" else 2)
                    if not Evaluator.within(kind, b, val) and (b - val) * (ours - val) > 0:
                        line += (f" Even straight flight (`none`) gives {bt} here, also beyond the tolerance on "
                                 "the same side: the difference comes at least partly from the scenarios or the "
                                 "metric, not from the planner.")
                    else:
                        line += f" Straight flight (`none`) gives {bt}."
                L.append(line)
        ne = [(c, v) for c, v in results if v.status == "not evaluated"]
        if ne:
            L.append("")
            L.append("Not evaluated: " + "; ".join(f"`{c['id']}` ({v.note})" for c, v in ne) + ".")
        L.append("")
    # baseline
    if BASELINE in study.planners:
        if worse:
            L.append("Against straight flight, these planners keep significantly fewer UAVs alive than `none` "
                     "(paired interval wholly below 0): " + "; ".join(
                         f"`{p}` with {n} UAVs in {ffield(f)} m ({a:.3f} vs {b:.3f})" for f, n, p, a, b in worse)
                     + ". Avoidance that does worse than no avoidance is a result, not noise, at this sample size.")
        else:
            L.append("No planner keeps significantly fewer UAVs alive than straight flight (`none`) in any "
                     "configuration of this study.")
        if better:
            L.append(f"In {len(better)} configuration(s) a planner keeps significantly more alive: "
                     + "; ".join(f"`{p}` with {n} UAVs in {ffield(f)} m ({a:.3f} vs {b:.3f})"
                                 for f, n, p, a, b in better) + ".")
        top_f, top_n = min(study.fields), max(study.counts)
        base = stats.get(("survival_rate", top_f, top_n, BASELINE))
        if base:
            L.append(f"The baseline's own survival rate at the densest configuration ({top_n} UAVs, "
                     f"{ffield(top_f)} m) is {base['mean']:.3f}, which is the level any avoidance method must beat there.")
        L.append("")
    n_per = sorted(set(len(v) for v in study.groups.values()))
    L.append("Caveats: the thesis's numbers are read from its text about plots of 100 runs per configuration; "
             f"this study has {' to '.join(map(str, sorted({n_per[0], n_per[-1]})))} run(s) per configuration, so a probability "
             f"carries a sampling error of up to about ±{1.96 * 0.5 / math.sqrt(max(1, min(n_per))):.2f} and "
             "maxima and 99th percentiles depend on one or two extreme runs. The simulator is not the thesis's: "
             "kinematics, tick, crash rule and the conflict count follow SPEC and may shift absolute levels "
             "even where the orderings agree.")
    return L
