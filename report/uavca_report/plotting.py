"""Matplotlib with the Agg backend, for every figure of the report, and the one way a figure is
saved (PNG and SVG, each written whole, with no date or software version in it)."""
import os
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .files import publish  # noqa: E402

# every planner's colour comes from the registry, through study.json's planner_info; a planner
# it does not name (an older study folder) takes one of EXTRA_COLORS by its place among those
EXTRA_COLORS = ["#7b4173", "#637939", "#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363"]

# pinned so that the same input gives byte-identical SVGs (their ids hash with the salt)
STYLE = {"svg.hashsalt": "uavca", "font.size": 9, "axes.titlesize": 10}


def save_figure(fig, figdir, name):
    for ext in ("png", "svg"):
        path = os.path.join(figdir, f"{name}.{ext}")
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=f".{ext}.tmp", dir=figdir)
        os.close(fd)
        try:
            if ext == "png":
                fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
            else:
                fig.savefig(tmp, format="svg", metadata={"Date": None, "Creator": None})
            publish(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
    plt.close(fig)


def planner_color(study, p):
    info = study.settings.get("planner_info")
    colour = info.get(p, {}).get("colour") if isinstance(info, dict) else None
    if isinstance(colour, str) and colour:
        return colour
    unnamed = [q for q in study.planners if not (isinstance(info, dict) and q in info)]
    return EXTRA_COLORS[unnamed.index(p) % len(EXTRA_COLORS)] if p in unnamed else EXTRA_COLORS[0]


def count_colors(counts):
    cmap = plt.get_cmap("viridis")
    if len(counts) == 1:
        return {counts[0]: cmap(0.3)}
    return {n: cmap(0.05 + 0.8 * i / (len(counts) - 1)) for i, n in enumerate(counts)}
