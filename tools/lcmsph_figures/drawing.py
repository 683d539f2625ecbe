"""Drawing helpers shared by the figures: the mold in centimetres, gates, vents, file output."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .geometry import Mold  # noqa: E402

CM = 100.0  # metres -> centimetres
KPA = 1e-3  # pascals -> kilopascals
DPI = 150
GATE_COLOUR = "#d62728"
VENT_COLOUR = "#1f4fd6"
RUN_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22", "#17becf"]
GATE_STYLES = ["-", "--", ":", "-."]


def draw_mold(ax, mold: Mold, openings: bool = True, lw: float = 1.0, zorder: float = 3):
    """Outline and holes as black lines, gates (thick red) and vents (thick blue). Returns the
    legend handles for what was drawn."""
    o = mold.closed_outline() * CM
    ax.plot(o[:, 0], o[:, 1], color="black", lw=lw, zorder=zorder)
    for hole in mold.holes:
        b = hole.boundary() * CM
        ax.plot(b[:, 0], b[:, 1], color="black", lw=lw, zorder=zorder)
    handles = [Line2D([], [], color="black", lw=lw, label="mold wall")]
    if not openings:
        return handles
    for kind, items, colour in (("gate", mold.gates, GATE_COLOUR), ("vent", mold.vents,
                                                                     VENT_COLOUR)):
        for op in items:
            if op.ring is not None:
                ax.plot(op.ring[:, 0] * CM, op.ring[:, 1] * CM, color=colour, lw=4, zorder=zorder + 1)
                continue
            seg = [op.start * CM, op.end * CM]
            ax.plot([seg[0][0], seg[1][0]], [seg[0][1], seg[1][1]], color=colour, lw=4,
                    solid_capstyle="butt", zorder=zorder + 1)
        if items:
            names = ", ".join(op.name for op in items)
            plural = "s" if len(items) > 1 else ""
            handles.append(Line2D([], [], color=colour, lw=4, label=f"{kind}{plural} ({names})"))
    return handles


def mold_axes(ax, mold: Mold, margin: float = 0.04, labels: bool = True):
    """Equal-aspect axes around the mold, lengths in cm."""
    xmin, xmax, ymin, ymax = (v * CM for v in mold.bbox())
    pad = margin * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    if labels:
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("y (cm)")


def mold_aspect(mold: Mold) -> float:
    """Width over height of the mold's bounding box."""
    xmin, xmax, ymin, ymax = mold.bbox()
    return (xmax - xmin) / max(ymax - ymin, 1e-12 * (xmax - xmin))


def legend_columns(labels: list[str], width_in: float, fontsize: float = 9.0) -> int:
    """The most columns a legend of these labels can have and still fit in width_in inches
    (matplotlib fills the columns top to bottom first; text width estimated from its length)."""
    if not labels:
        return 1
    widths = [0.55 * fontsize / 72.0 * len(text) + 0.6 for text in labels]
    for ncol in range(len(labels), 0, -1):
        # as matplotlib splits the entries: the first `large` columns hold one entry more
        rows, large = divmod(len(labels), ncol)
        sizes = [rows + 1] * large + [rows] * (ncol - large)
        starts = [sum(sizes[:k]) for k in range(ncol)]
        total = sum(max(widths[a:a + n]) for a, n in zip(starts, sizes) if n)
        if total <= width_in:
            return ncol
    return 1


def save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def points_per_metre(ax, fig) -> float:
    """Display points per metre of data along x in a laid-out equal-aspect axes (data in cm)."""
    ax.apply_aspect()
    pos = ax.get_position()
    x0, x1 = ax.get_xlim()
    return pos.width * fig.get_figwidth() * 72.0 / (x1 - x0) * CM
