"""What every rule of the thesis statements shares: the tolerances, the verdict, and the
registry that the rules join by the decorator `rule`.

A rule is a small class. One that judges a single statement of thesis-figures.json names it by
`id`; one that judges a kind of value statement ("P(conflicts <= 100) = 0.01") has no id and says
which statements it takes in `matches`. `Evaluator.evaluate` asks the rule of the statement's id
first, then the value rules in the order they were registered."""
# tolerances of the rules (documented in the report and in report/README.md)
PROB_TOL = 0.05               # probabilities: within 0.05 absolute
REL_TOL = 0.15                # ratios and continuous values: within 15 % relative
COUNT_TOL = 1                 # counts of UAVs: within 1 UAV


class Verdict:
    def __init__(self, status, ours, thesis, baseline="", note="", diff=""):
        self.status, self.ours, self.thesis, self.baseline, self.note = status, ours, thesis, baseline, note
        self.diff = diff          # "+0.59", "-61%": how far this study is from the thesis's value
        self.nums = None          # (kind, thesis value, ours, baseline, column) for value claims
        # (kind, signed distance from the thesis) in the rule's units ("prob" absolute, "rel"
        # relative, "count" UAVs; "cdf" one CDF minus another, which matches once below 0), so
        # that two studies of one claim compare; None for the rules with several parts that no
        # one number orders
        self.gap = None


def not_eval(reason, thesis=""):
    return Verdict("not evaluated", "—", thesis, "", reason)


def as_list(x):
    if x is None:
        return None
    return list(x) if isinstance(x, (list, tuple)) else [x]


def claim_thesis_text(c):
    if "value" in c:
        v = c["value"]
        return f"{c.get('metric', '')} = {v}" + (f" {c['unit']}" if c.get("unit") else "")
    return f"{c.get('metric', '')}: {c.get('relation', '')}"


def metric_column(text):
    t = text.lower()
    if "conflict" in t:
        return "conflicts"
    if "deviation" in t:
        return "deviation_ratio_mean"
    if "surviv" in t:
        return "survival_rate"
    if "crash" in t:
        return "crashed_uavs"
    return None


class Rule:
    """The rule of one thesis statement (by `id`) or of a kind of value statement (`matches`)."""

    id = None

    def matches(self, claim):
        return claim.get("id") == self.id

    def evaluate(self, ev, c):
        """The Verdict of statement `c` on the study of Evaluator `ev`."""
        raise NotImplementedError


BY_ID = {}          # statement id -> its rule
VALUE_RULES = []    # rules of value statements, in the order they are asked


def rule(cls):
    """Class decorator: registers one instance of a Rule subclass."""
    r = cls()
    if r.id is None:
        VALUE_RULES.append(r)
    elif r.id in BY_ID:
        raise ValueError(f"two rules for the statement {r.id}")
    else:
        BY_ID[r.id] = r
    return cls
