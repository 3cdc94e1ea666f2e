"""Text of numbers, tables and the study's settings, as report.md shows them."""
import math

import numpy as np


def fnum(v, dec=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return f"{v:.{dec}f}"


def ffield(f):
    return f"{int(f)}" if float(f).is_integer() else f"{f:g}"


def with_ci(m, lo, hi, dec, sign=False):
    """`mean [lo, hi]`, with a sign on each number for differences."""
    if not math.isfinite(m):
        return "n/a"

    def f(v):
        if not math.isfinite(v):
            return "n/a"
        return f"{v:+.{dec}f}" if sign else f"{v:.{dec}f}"
    return f"{f(m)} [{f(lo)}, {f(hi)}]"


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |")
    return "\n".join(out)


def figure_md(title, name, caption):
    return [f"#### {title}", "", f"![{caption}](figures/{name}.png)", "",
            f"*{caption}.* [SVG](figures/{name}.svg)", ""]


def setting_text(v):
    """A study.json value as table text: dicts as `key=value` lists, empty ones as "none"."""
    if isinstance(v, dict):
        if not v:
            return "none"
        return "; ".join(f"{k}: {setting_text(x)}" if isinstance(x, dict) else f"`{k}={x}`"
                         for k, x in sorted(v.items()))
    if isinstance(v, list):
        return ", ".join(str(x) for x in v)
    return str(v)


def param_text(study, name, default):
    v = (study.settings.get("params") or {}).get(name, default)
    try:
        return f"{float(v):g}"
    except (TypeError, ValueError):
        return str(v)


def conflict_distance(study):
    """The distance under which a pair counts as a conflict, as the study ran it (text)."""
    return param_text(study, "conflict_distance_m", "30")


def astar_form(study):
    """Which form the A* searches flew (issue 17), from the planner parameters as run; None when
    the study has no A* planner."""
    planners = study.settings.get("planners") or study.planners
    if not any(str(p).startswith("astar") for p in planners):
        return None
    pp = study.settings.get("planner_params") or {}
    motion, danger = pp.get("astar.motion", "grid"), pp.get("astar.danger_model", "cell")
    if motion == "flyable" and danger == "swept":
        text = "swept, flyable: moves at the turn rate from the UAV's own pose, dangerous grids swept over each move"
    elif motion == "grid" and danger == "cell":
        text = "the thesis's as printed: 8 headings a cell, dangerous grids at the arrival cell and step"
    else:
        text = "mixed"
    return f"{text} (`astar.motion={motion}`, `astar.danger_model={danger}`)"


def courses_origin(s):
    """Where a course study's scenarios came from: the folder, and the courses' north-west corners."""
    names = s.get("courses") or []
    folder = s.get("courses_folder")
    corners = sorted({tuple(v) for v in (s.get("course_origins") or {}).values()})
    text = f"{len(names)} course files" + (f" from `{folder}`" if folder else "")
    if len(corners) == 1:
        text += f"; north-west corner ({corners[0][0]:.6f}, {corners[0][1]:.6f})"
    elif corners:
        text += f"; {len(corners)} north-west corners, e.g. ({corners[0][0]:.6f}, {corners[0][1]:.6f})"
    return text + ": " + ", ".join(f"`{n}`" for n in names)
