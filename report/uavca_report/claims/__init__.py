"""The thesis's statements (thesis-figures.json) judged on a study: a registry of small rule
classes (one per statement that needs its own, and one per kind of value statement), asked by
the Evaluator. Importing the package registers every rule."""
from . import conflicts, crashes, deviation, survival, values  # noqa: F401  (they register)
from .base import BY_ID, COUNT_TOL, PROB_TOL, REL_TOL, VALUE_RULES, Rule, Verdict, as_list, not_eval, rule
from .evaluator import Evaluator

__all__ = ["BY_ID", "COUNT_TOL", "PROB_TOL", "REL_TOL", "VALUE_RULES", "Evaluator", "Rule", "Verdict",
           "as_list", "not_eval", "rule"]
