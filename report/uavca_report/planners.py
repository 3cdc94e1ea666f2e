"""The planners the report gives a role: the baseline, the thesis's own three and its two
heuristics, the comparison's reference, and the planners standing for Holt's algorithms [17]."""

BASELINE = "none"
THESIS_PLANNERS = (BASELINE, "astar-conservative", "astar-aggressive")   # the thesis's own study
HEURISTIC_PLANNER = {"conservative": "astar-conservative", "aggressive": "astar-aggressive"}
REFERENCE = "astar-conservative"   # the paired reference: the planner the thesis sets against [17]
HOLT = {"MILP": "milp", "APF": "apf", "DSAS": "dsas"}   # the algorithms of Holt [17] -> planner name


def is_comparison(study):
    """A comparison study: the compare preset, or any planner beyond the thesis's three."""
    return (study.settings.get("preset") == "compare"
            or any(p not in THESIS_PLANNERS for p in study.planners))
