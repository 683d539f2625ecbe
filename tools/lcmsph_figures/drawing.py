"""Drawing helpers shared by the figures: the mold in centimetres, gates, vents, preform zones,
sensors, dry spots, file output."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.patheffects as patheffects  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .geometry import Mold  # noqa: E402

CM = 100.0  # metres -> centimetres
KPA = 1e-3  # pascals -> kilopascals
DPI = 150
GATE_COLOUR = "#d62728"
VENT_COLOUR = "#1f4fd6"
ZONE_COLOUR = "#00c8f0"  # cyan: apart from viridis, dry-spot pink, gates, vents, the first runs
DRY_SPOT_COLOUR = "#8b0000"  # dark red: dark against the dry pink, apart from the gates' red
RUN_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22", "#17becf"]
GATE_STYLES = ["-", "--", ":", "-."]


def fmt_time(t: float) -> str:
    if not math.isfinite(t):
        return "nan"
    return f"{t:.2f}" if abs(t) >= 0.1 or t == 0 else f"{t:.3g}"


def draw_mold(ax, mold: Mold, openings: bool = True, lw: float = 1.0, zorder: float = 3):
    """Outline and holes as black lines, preform zones (thin dashed cyan, named), gates (thick
    red), vents (thick blue) and sensors (small named diamonds). Returns the legend handles for
    what was drawn."""
    o = mold.closed_outline() * CM
    ax.plot(o[:, 0], o[:, 1], color="black", lw=lw, zorder=zorder)
    for hole in mold.holes:
        b = hole.boundary() * CM
        ax.plot(b[:, 0], b[:, 1], color="black", lw=lw, zorder=zorder)
    handles = [Line2D([], [], color="black", lw=lw, label="mold wall")]
    if mold.zones:
        handles.append(draw_zones(ax, mold, zorder=zorder - 0.5))
    if openings:
        handles += draw_openings(ax, mold, zorder + 1)
    if mold.sensors:
        handles.append(draw_sensors(ax, mold, zorder=zorder + 2))
    return handles


def draw_openings(ax, mold: Mold, zorder: float = 4) -> list[Line2D]:
    """Gates as thick red and vents as thick blue segments (or rings round a hole). Returns a
    legend handle for the gates and one for the vents, where there are any."""
    handles = []
    for kind, items, colour in (("gate", mold.gates, GATE_COLOUR), ("vent", mold.vents,
                                                                     VENT_COLOUR)):
        for op in items:
            if op.ring is not None:
                ax.plot(op.ring[:, 0] * CM, op.ring[:, 1] * CM, color=colour, lw=4, zorder=zorder)
                continue
            seg = [op.start * CM, op.end * CM]
            ax.plot([seg[0][0], seg[1][0]], [seg[0][1], seg[1][1]], color=colour, lw=4,
                    solid_capstyle="butt", zorder=zorder)
        if items:
            names = ", ".join(op.name for op in items)
            plural = "s" if len(items) > 1 else ""
            handles.append(Line2D([], [], color=colour, lw=4, label=f"{kind}{plural} ({names})"))
    return handles


def draw_closed_vents(ax, mold: Mold, closings: list[tuple[str, float]], zorder: float = 4.5) -> list[Line2D]:
    """Vents clamped shut during the run: white dashes over their blue, one legend handle each with
    the time it closed."""
    handles = []
    times = dict(closings)
    for op in mold.vents:
        if op.name not in times or op.ring is not None:
            continue
        seg = np.array([op.start, op.end]) * CM
        ax.plot(seg[:, 0], seg[:, 1], color="white", lw=1.6, ls=(0, (3, 2)), zorder=zorder)
        handles.append(Line2D([], [], color=VENT_COLOUR, lw=4, ls=(0, (3, 1)),
                              label=f"vent {op.name} closed at t = {fmt_time(times[op.name])} s"))
    return handles


SENSOR_MARKER = {"marker": "D", "ms": 5, "mfc": "white", "mec": "black", "mew": 1.0}


def draw_sensors(ax, mold: Mold, zorder: float = 5):
    """Each sensor as a small white diamond edged in black, its name in small text on the side
    towards the middle of the mold (so that it stays inside the axes). Returns the legend
    handle, which lists the sensors."""
    xmin, xmax, _, _ = mold.bbox()
    for sensor in mold.sensors:
        x, y = sensor.at * CM
        ax.plot([x], [y], ls="", zorder=zorder, **SENSOR_MARKER)
        left = sensor.at[0] > 0.5 * (xmin + xmax)
        ax.annotate(sensor.name, (x, y), xytext=(-5 if left else 5, 0),
                    textcoords="offset points", ha="right" if left else "left", va="center",
                    fontsize=7, zorder=zorder + 0.1, annotation_clip=True,
                    path_effects=[patheffects.withStroke(linewidth=2, foreground="white")])
    names = ", ".join(s.name for s in mold.sensors)
    plural = "s" if len(mold.sensors) > 1 else ""
    return Line2D([], [], ls="", label=f"sensor{plural} ({names})", **SENSOR_MARKER)


def draw_zones(ax, mold: Mold, lw: float = 0.9, zorder: float = 2.5):
    """Each zone's outline and holes as a thin dashed line, clipped to the axes and leaving their
    limits alone (zones may reach past the mold), and its name at the centroid of its part inside
    the mold. Returns the legend handle, which lists the zones with their preform numbers."""
    for zone in mold.zones:
        for b in zone.boundaries():
            # added as a bare artist, so that the data limits (autoscaling) never see it
            ax.add_artist(Line2D(b[:, 0] * CM, b[:, 1] * CM, color=ZONE_COLOUR, lw=lw,
                                 ls=(0, (4, 2)), transform=ax.transData, clip_on=True,
                                 zorder=zorder))
        anchor = mold.zone_anchor(zone)
        if anchor is not None:
            ax.text(anchor[0] * CM, anchor[1] * CM, zone.name, color=ZONE_COLOUR, fontsize=7,
                    ha="center", va="center", clip_on=True, zorder=zorder + 0.4,
                    path_effects=[patheffects.withStroke(linewidth=2, foreground="white")])
    entries = "; ".join(f"{z.name}: {z.label}" if z.label else z.name for z in mold.zones)
    plural = "s" if len(mold.zones) > 1 else ""
    return Line2D([], [], color=ZONE_COLOUR, lw=lw, ls=(0, (4, 2)),
                  label=f"zone{plural} ({entries})")


DRY_SPOT_LW = 1.6
DRY_SPOT_MARKER = {"marker": "x", "ms": 6, "mew": 1.6, "color": DRY_SPOT_COLOUR}
_WHITE_EDGE = [patheffects.withStroke(linewidth=2, foreground="white")]


def draw_dry_spot_outline(ax, xc: np.ndarray, yc: np.ndarray, inside: np.ndarray,
                          zorder: float = 2.7):
    """A solid dark-red line round the lattice nodes where `inside` (ny, nx) is True (node
    coordinates xc, yc in m): the contour at 0.5 of the indicator, halfway between a spot's nodes
    and their neighbours. The grid is padded with a row of outside nodes all round, so that a spot
    against the wall is closed along the wall too (half a spacing past its last node row)."""
    dx = float(xc[1] - xc[0]) if xc.size > 1 else float(yc[1] - yc[0]) if yc.size > 1 else 1.0
    xp = np.concatenate([[xc[0] - dx], xc, [xc[-1] + dx]])
    yp = np.concatenate([[yc[0] - dx], yc, [yc[-1] + dx]])
    ax.contour(xp * CM, yp * CM, np.pad(inside.astype(float), 1), levels=[0.5],
               colors=[DRY_SPOT_COLOUR], linewidths=DRY_SPOT_LW, linestyles="solid",
               zorder=zorder)


def draw_dry_spot_label(ax, mold: Mold, box, centroid, text: str, fontsize: float = 7.5,
                        zorder: float = 6):
    """A dry spot's label: centred on its centroid (m) where the spot's box (xmin, xmax, ymin,
    ymax, m) can hold it (or, in a thin mold, spans most of its height), else just below or above
    the box (towards the middle of the mold first), else beside it, so that a small spot is not
    hidden under its own label. The text size in data units is estimated from the axes' present
    size."""
    w, h = _text_extent(ax, text, fontsize)
    gap = 0.6 * h
    bx0, bx1, by0, by1 = box
    mx0, mx1, my0, my1 = mold.bbox()
    cx, cy = centroid
    place = None
    if bx1 - bx0 >= 1.15 * w and by1 - by0 >= min(2.5 * h, 0.6 * (my1 - my0)):
        place = (cx, cy, "center", "center")
    else:
        x = min(max(cx, mx0 + 0.5 * w), mx1 - 0.5 * w)
        y = min(max(cy, my0 + 0.5 * h), my1 - 0.5 * h)
        below = (x, by0 - gap, "center", "top", by0 - gap - h >= my0)
        above = (x, by1 + gap, "center", "bottom", by1 + gap + h <= my1)
        right = (bx1 + gap, y, "left", "center", bx1 + gap + w <= mx1)
        left = (bx0 - gap, y, "right", "center", bx0 - gap - w >= mx0)
        upper = cy > 0.5 * (my0 + my1)
        for *where, fits in ((below, above) if upper else (above, below)) + (right, left):
            if fits:
                place = tuple(where)
                break
    x, y, ha, va = place or (cx, cy, "center", "center")
    ax.text(x * CM, y * CM, text, color=DRY_SPOT_COLOUR, fontsize=fontsize, ha=ha, va=va,
            clip_on=True, zorder=zorder, path_effects=_WHITE_EDGE)


def _text_extent(ax, text: str, fontsize: float) -> tuple[float, float]:
    """Rough width and height of one line of text, in m of data (cm axes), from its length (as
    legend_columns does) and the axes' present size; generous, as the layout may shrink it."""
    pos = ax.get_position()
    fig = ax.get_figure()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    per_in_x = (x1 - x0) / CM / max(pos.width * fig.get_figwidth(), 1e-6)
    per_in_y = (y1 - y0) / CM / max(pos.height * fig.get_figheight(), 1e-6)
    width_in = 1.2 * 0.55 * fontsize / 72.0 * len(text)
    return width_in * per_in_x, 1.3 * fontsize / 72.0 * per_in_y


def draw_dry_spot_marker(ax, mold: Mold, at, text: str, fontsize: float = 7,
                         zorder: float = 6):
    """A small dark-red cross at `at` (m) with its text on the side towards the middle of the
    mold (as draw_sensors does), for a spot known only by its centroid."""
    xmin, xmax, _, _ = mold.bbox()
    x, y = at[0] * CM, at[1] * CM
    ax.plot([x], [y], ls="", zorder=zorder, **DRY_SPOT_MARKER)
    left = at[0] > 0.5 * (xmin + xmax)
    ax.annotate(text, (x, y), xytext=(-6 if left else 6, 0), textcoords="offset points",
                ha="right" if left else "left", va="center", fontsize=fontsize,
                color=DRY_SPOT_COLOUR, zorder=zorder + 0.1, annotation_clip=True,
                path_effects=_WHITE_EDGE)


def dry_spot_outline_handle(label: str) -> Line2D:
    return Line2D([], [], color=DRY_SPOT_COLOUR, lw=DRY_SPOT_LW, label=label)


def dry_spot_marker_handle(label: str) -> Line2D:
    return Line2D([], [], ls="", label=label, **DRY_SPOT_MARKER)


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
