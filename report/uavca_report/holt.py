"""The thesis's section 4.6 against a comparison study: its four statements about Holt's MILP,
APF and DSAS [17], each checked on the study's planners of those names."""
from .claims.base import PROB_TOL
from .formatting import ffield, fnum, md_table, with_ci
from .planners import HEURISTIC_PLANNER, HOLT, REFERENCE
from .statistics import bootstrap_diff_ci, mean

LOW_DENSITY_FIELD = 1000.0    # thesis 4.6's "field with lower density" (Fig. 4.12)
HIGH_DENSITY_FIELD = 500.0    # Fig. 4.11
THESIS_DENSE_UAVS = 16        # "16 UAVs" and "larger than 16" in thesis 4.6
HIGH_SURVIVAL = 0.90          # thesis 4.6: "larger than 90 %"
GREAT_DROP = 0.10             # our reading of "drops greatly": 0.10 of survival rate or more


def holt_planner(study, name):
    """The planner of this study standing for one of Holt's algorithms: the exact name, else the
    first planner whose name contains it."""
    key = HOLT[name]
    if key in study.planners:
        return key
    return next((p for p in study.planners if key in p.lower()), None)


def above(cmp, field, n, pa, pb, strict=True):
    """Whether pa's survival is above pb's: agrees when the means are in that order, differs when
    the paired interval lies wholly on the other side, otherwise "cannot say"."""
    k, m, lo, hi = cmp.diff("survival_rate", field, n, pa, pb)
    if not k:
        return "cannot say", "no common scenarios"
    txt = f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]"
    if m > 0 or (m == 0 and not strict):
        return "agrees", txt + (" (significant)" if lo > 0 else " (within the interval)")
    if hi < 0:
        return "differs", txt
    return "cannot say", txt + " (within the interval)"


def combine(verdicts):
    if any(v == "differs" for v in verdicts):
        return "differs"
    if verdicts and all(v == "agrees" for v in verdicts):
        return "agrees"
    return "cannot say"


def thesis46_lines(cmp):
    L = ["### Against the thesis's section 4.6", "",
         "Section 4.6 of the thesis compares its conservative A\\* with Holt's MILP, APF and DSAS (\"A\\*\" in "
         "Fig. 4.11 and 4.12), whose numbers come from Holt's own simulator. Each statement is checked on this "
         "study's planners of those names. Rules: an order (A above B) **agrees** when the mean survival rates "
         "are in that order, **differs** when the paired 95 % interval of A − B lies wholly below 0, and is "
         "*cannot say* when A is below B within the interval; a level (above 90 %) agrees when every mean is "
         "above it and differs when an interval lies wholly below it; \"drops greatly\" is read as a loss of "
         f"at least {GREAT_DROP:g} survival rate. A statement agrees when all its parts agree and differs when "
         "any part differs.", ""]
    rows = []
    for fn in (s46_milp, s46_apf_low, s46_apf_drop, s46_dsas):
        thesis, ours, verdict, rule = fn(cmp)
        rows.append((thesis, ours, {"agrees": "**agrees**", "differs": "**differs**"}.get(verdict, verdict), rule))
    L += [md_table(["thesis (sec. 4.6)", "this study", "verdict", "rule / note"], rows), ""]
    na = sum(1 for r in rows if r[2] == "**agrees**")
    nd = sum(1 for r in rows if r[2] == "**differs**")
    nc = len(rows) - na - nd
    L += [f"Of these {len(rows)} statements, {na} {'agrees' if na == 1 else 'agree'} with this study, {nd} "
          f"{'differs' if nd == 1 else 'differ'} and {nc} cannot be decided from it. A difference says how "
          "this project's implementations behave on its scenarios, not that Holt's figures are wrong: the planners, the simulator and the crash rule are "
          "not his.", ""]
    return L


def s46_milp(cmp):
    study = cmp.s
    field, n = HIGH_DENSITY_FIELD, THESIS_DENSE_UAVS
    thesis = (f"With {n} UAVs in the {ffield(field)} m field MILP has the best survival of Holt's results "
              "(Fig. 4.11), and the conservative A\\* is slightly above it")
    milp = holt_planner(study, "MILP")
    missing = [x for x, ok in (("a MILP planner", milp), (f"`{REFERENCE}`", REFERENCE in study.planners),
                               (f"{n} UAVs in the {ffield(field)} m field", (field, n) in cmp.configs)) if not ok]
    if missing or not cmp.ran(field, n, milp) or not cmp.ran(field, n, REFERENCE):
        return thesis, "—", "cannot say", "the study lacks " + (", ".join(missing) or "those runs")
    rivals = [p for p in (holt_planner(study, "APF"), holt_planner(study, "DSAS")) if p and cmp.ran(field, n, p)]
    sv = lambda p: fnum(cmp.mean("survival_rate", field, n, p), 3)  # noqa: E731
    parts, notes = [], []
    for r in rivals:
        v, txt = above(cmp, field, n, milp, r, strict=False)
        parts.append(v)
        notes.append(f"`{milp}` − `{r}` {txt}: {v}")
    v, txt = above(cmp, field, n, REFERENCE, milp)
    parts.append(v)
    notes.append(f"`{REFERENCE}` − `{milp}` {txt}: {v}")
    ours = ", ".join(f"`{p}` {sv(p)}" for p in [REFERENCE, milp] + rivals)
    others = [p for p in study.planners if p not in [REFERENCE, milp] + rivals and cmp.ran(field, n, p)]
    best = cmp.best(field, n)[0]
    note = "; ".join(notes) + (f"; the best of all this study's planners there is `{best}`" if others else "")
    return thesis, ours, combine(parts), note


def s46_apf_low(cmp):
    study = cmp.s
    field = LOW_DENSITY_FIELD
    thesis = ("APF has the highest survival rate in the field with lower density "
              f"(the {ffield(field)} m field, Fig. 4.12)")
    apf = holt_planner(study, "APF")
    counts = [n for f, n in cmp.configs if f == field]
    if not apf or not counts:
        why = "an APF planner" if not apf else f"the {ffield(field)} m field"
        return thesis, "—", "cannot say", "the study lacks " + why
    rivals = [p for p in (holt_planner(study, "MILP"), holt_planner(study, "DSAS"), REFERENCE) if p and p != apf]
    parts, ours, notes = [], [], []
    for n in counts:
        if not cmp.ran(field, n, apf):
            continue
        vs = []
        for r in rivals:
            if cmp.ran(field, n, r):
                v, txt = above(cmp, field, n, apf, r, strict=False)
                vs.append(v)
                if v != "agrees":
                    notes.append(f"{n} UAVs: `{apf}` − `{r}` {txt}")
        parts += vs
        ours.append(f"{n}: {fnum(cmp.mean('survival_rate', field, n, apf), 3)} ({combine(vs)})")
        leader = cmp.best(field, n)[0]
        if leader not in [apf] + rivals:
            k, m, lo, hi = cmp.diff("survival_rate", field, n, leader, apf)
            if k and lo > 0:
                notes.append(f"{n} UAVs: `{leader}`, not one of the thesis's planners, is significantly above APF")
    rule = (f"APF against {', '.join(f'`{r}`' for r in rivals)} (the planners of Fig. 4.12) at each UAV count; "
            + ("; ".join(notes) if notes else "APF's mean is the highest at every count"))
    return thesis, f"`{apf}` by UAV count: " + "; ".join(ours), combine(parts), rule


def s46_apf_drop(cmp):
    study = cmp.s
    field, n0 = HIGH_DENSITY_FIELD, THESIS_DENSE_UAVS
    thesis = f"APF's survival rate drops greatly in the {ffield(field)} m field with more than {n0} UAVs"
    apf = holt_planner(study, "APF")
    big = [n for f, n in cmp.configs if f == field and n > n0]
    if not apf or not big or not cmp.ran(field, n0, apf):
        why = ("an APF planner" if not apf else f"runs with more than {n0} UAVs in the {ffield(field)} m field"
               if not big else f"APF runs with {n0} UAVs in the {ffield(field)} m field")
        return thesis, "—", "cannot say", "the study lacks " + why
    parts, ours, notes = [], [], []
    base = study.values("survival_rate", field, n0, apf)
    for n in big:
        v = study.values("survival_rate", field, n, apf)
        if not len(v):
            continue
        drop = mean(base) - mean(v)
        lo, hi = bootstrap_diff_ci(base, v, f"s46|drop|{field}|{n0}|{n}|{apf}")
        verdict = ("agrees" if drop >= GREAT_DROP and lo > 0 else "differs" if hi < GREAT_DROP else "cannot say")
        parts.append(verdict)
        ours.append(f"{n0} → {n} UAVs: {mean(base):.3f} → {mean(v):.3f}, drop {drop:+.3f} [{lo:+.3f}, {hi:+.3f}]")
        if REFERENCE in study.planners and cmp.ran(field, n, REFERENCE) and cmp.ran(field, n0, REFERENCE):
            rd = cmp.mean("survival_rate", field, n0, REFERENCE) - cmp.mean("survival_rate", field, n, REFERENCE)
            notes.append(f"`{REFERENCE}` drops {rd:+.3f} over the same step")
    rule = (f"agrees when the mean drop is at least {GREAT_DROP:g} and its 95 % bootstrap interval (runs of the "
            f"two UAV counts resampled independently) excludes 0; differs when the whole interval is below "
            f"{GREAT_DROP:g}" + ("; " + "; ".join(notes) if notes else ""))
    return thesis, f"`{apf}`: " + "; ".join(ours), combine(parts), rule


def s46_dsas(cmp):
    study = cmp.s
    field = LOW_DENSITY_FIELD
    thesis = (f"DSAS (\"A\\*\" in Fig. 4.12) survives above {HIGH_SURVIVAL:.0%} in the {ffield(field)} m field, "
              "similar to the thesis's heuristics")
    dsas = holt_planner(study, "DSAS")
    counts = [n for f, n in cmp.configs if f == field and dsas and cmp.ran(field, n, dsas)]
    if not dsas or not counts:
        why = "a DSAS planner" if not dsas else f"DSAS runs in the {ffield(field)} m field"
        return thesis, "—", "cannot say", "the study lacks " + why
    parts, ours, notes = [], [], []
    heur = [p for p in HEURISTIC_PLANNER.values() if p in study.planners]
    for n in counts:
        m, lo, hi = cmp.ci("survival_rate", field, n, dsas)
        parts.append("agrees" if m > HIGH_SURVIVAL else "differs" if hi < HIGH_SURVIVAL else "cannot say")
        ours.append(f"{n}: {with_ci(m, lo, hi, 3)}")
        for h in heur:
            if not cmp.ran(field, n, h):
                continue
            k, d, a, b = cmp.diff("survival_rate", field, n, dsas, h)
            similar = k and (abs(d) <= PROB_TOL or a <= 0 <= b)
            parts.append("agrees" if similar else "differs")
            if not similar:
                notes.append(f"{n} UAVs: `{dsas}` − `{h}` {d:+.3f} [{a:+.3f}, {b:+.3f}], not similar")
    if not heur:
        notes.append("the study ran neither thesis heuristic, so the similarity is not checked")
    elif not notes:
        notes.append("similar to " + " and ".join(f"`{h}`" for h in heur) + " at every UAV count")
    rule = (f"every mean above {HIGH_SURVIVAL:g}; similar to a heuristic means a paired difference within "
            f"±{PROB_TOL} or an interval that includes 0" + ("; " + "; ".join(notes) if notes else ""))
    return thesis, f"`{dsas}` by UAV count: " + "; ".join(ours), combine(parts), rule
