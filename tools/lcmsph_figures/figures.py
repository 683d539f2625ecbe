"""The figures of one run: snapshots, wetted fraction, gate pressure, sensor pressure,
fill-time map, and the manifest.json of what they show.

Each plot_* function writes one PNG and returns its path, filling `record` with what it drew (its
entry in manifest.json), or returns None and appends a line to `notes` when the run lacks what the
figure needs.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.colors import ListedColormap, Normalize
from matplotlib.cm import ScalarMappable
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from .drawing import (CM, KPA, RUN_COLOURS, draw_closed_vents, draw_mold, fmt_time, legend_columns,
                      mold_aspect, mold_axes, plt, points_per_metre, save)
from .dry_spot_figures import (DrySpotLocator, draw_dry_spots_on_map, draw_dry_spots_on_snapshot,
                               snapshot_dry_spot_handles)
from .fill_map import NotALatticeError, dry_time, lattice_map
from .manifest import (add_marker, drawn_from, plot_marker, plot_series, value_range,
                       write_manifest)
from .run_data import RunData, SnapshotFrame, pressure_column
from .vtp import RESIN, WALL

DRY_COLOUR = "#ff69b4"
WALL_PARTICLE_COLOUR = "#c8c8c8"
SNAPSHOT_TARGETS = (1.0, 0.1, 0.5, 0.25, 0.75)  # of the last snapshot's filled fraction


def choose_snapshots(run: RunData, count: int = 5) -> list[tuple[SnapshotFrame, float]]:
    """Up to `count` snapshots spread by filled fraction (about 10/25/50/75/100 % of the last
    one's), as (frame, filled fraction) in time order. Snapshots with no resin are left out
    unless there is nothing else."""
    frames = run.snapshots()
    if not frames:
        return []
    times = np.array([f.time if math.isfinite(f.time) else run.load_snapshot(f).time
                      for f in frames])
    frac = run.filled_fraction_at(times)
    candidates = [k for k in range(len(frames)) if frac[k] > 0] or [len(frames) - 1]
    final = max(frac[k] for k in candidates)
    chosen: list[int] = []
    for target in SNAPSHOT_TARGETS[:min(count, len(candidates))]:
        free = [k for k in candidates if k not in chosen]
        if target == 1.0:
            best = max(free, key=lambda k: times[k])
        else:
            best = min(free, key=lambda k: (abs(frac[k] - target * final), times[k]))
        chosen.append(best)
    chosen.sort(key=lambda k: times[k])
    return [(SnapshotFrame(frames[k].index, float(times[k]), frames[k].path), float(frac[k]))
            for k in chosen]


MAX_SNAPSHOT_COLUMNS = 2


@dataclass
class SnapshotLayout:
    """Where the panels of a snapshot figure go, in inches (figure size) and figure fractions."""

    size: tuple[float, float]
    panels: list[list[float]]  # [left, bottom, width, height] per panel, figure fractions
    colorbar: list[float]
    legend_y: float  # figure fraction of the legend's centre
    legend_columns: int


def snapshot_layout(count: int, aspect: float, legend_labels: list[str]) -> SnapshotLayout:
    """A grid of up to MAX_SNAPSHOT_COLUMNS columns of equal-aspect panels (aspect: width over
    height of a panel's data box), a colour bar on the right and the legend below, placed by
    hand so that no count from 1 to 6 can collapse an axes. A short last row is centred."""
    count = max(1, count)
    ncols = min(MAX_SNAPSHOT_COLUMNS, count)
    nrows = math.ceil(count / ncols)
    panel_w = 6.4 if ncols == 1 else 4.6
    panel_h = panel_w / aspect
    tallest = 4.2 if nrows > 1 else 5.5
    if panel_h > tallest:  # a tall mold: narrower panels
        panel_h, panel_w = tallest, tallest * aspect
    left, gap_x, right = 0.75, 0.8, 1.25
    top, title_h, below_h = 0.55, 0.32, 0.55  # suptitle; panel title; x tick labels and label
    width = left + ncols * panel_w + (ncols - 1) * gap_x + right
    ncol = legend_columns(legend_labels, width - 0.4)
    legend_h = 0.25 * math.ceil(max(1, len(legend_labels)) / ncol) + 0.3
    height = top + nrows * (title_h + panel_h + below_h) + legend_h
    panels = []
    for k in range(count):
        row, col = divmod(k, ncols)
        in_row = min(ncols, count - row * ncols)
        shift = 0.5 * (ncols - in_row) * (panel_w + gap_x)
        x = left + shift + col * (panel_w + gap_x)
        y_top = top + row * (title_h + panel_h + below_h) + title_h
        panels.append([x / width, 1.0 - (y_top + panel_h) / height, panel_w / width,
                       panel_h / height])
    grid_right = left + ncols * panel_w + (ncols - 1) * gap_x
    y_first = top + title_h
    y_last = top + (nrows - 1) * (title_h + panel_h + below_h) + title_h + panel_h
    colorbar = [(grid_right + 0.25) / width, 1.0 - y_last / height, 0.18 / width,
                (y_last - y_first) / height]
    return SnapshotLayout((width, height), panels, colorbar, 0.5 * legend_h / height, ncol)


def _padded_aspect(run: RunData, margin: float = 0.04) -> float:
    """Width over height of the data box mold_axes draws (the mold plus its margin)."""
    xmin, xmax, ymin, ymax = run.mold.bbox()
    pad = margin * max(xmax - xmin, ymax - ymin)
    return (xmax - xmin + 2 * pad) / (ymax - ymin + 2 * pad)


def plot_snapshots(run: RunData, path: Path, title: str, notes: list[str],
                   record: dict) -> Path | None:
    chosen = choose_snapshots(run)
    if not chosen:
        notes.append(f"no snapshots in {run.path} (no particles.pvd): skipped {path.name}")
        return None
    snaps = [(run.load_snapshot(f), frac) for f, frac in chosen]
    panels = [{"time_s": snap.time, "file": os.path.relpath(frame.path, run.path),
               "filled_fraction": frac} for (frame, _), (snap, frac) in zip(chosen, snaps)]
    pressures = np.concatenate([s["pressure"][s.of_kind(RESIN)] for s, _ in snaps]) * KPA \
        if all("pressure" in s.arrays for s, _ in snaps) else np.array([])
    pressures = pressures[np.isfinite(pressures)]
    if pressures.size:
        vmin = min(0.0, float(np.percentile(pressures, 0.5)))
        vmax = float(np.percentile(pressures, 99.5))
    else:
        vmin, vmax = 0.0, 1.0
    if vmax <= vmin:
        vmax = vmin + 1.0
    norm = Normalize(vmin, vmax)
    cmap = plt.get_cmap("viridis")
    record.update(panels=panels, pressure_range_kPa=[vmin, vmax])

    handles = [Line2D([], [], ls="", marker="o", color=cmap(0.6), label="resin (colour: pressure)"),
               Line2D([], [], ls="", marker="o", color=WALL_PARTICLE_COLOUR,
                      label="wall particles")]
    fig = plt.figure()
    handles += draw_mold(fig.add_axes([0, 0, 1, 1]), run.mold)  # for the legend's entries
    fig.clear()
    handles += snapshot_dry_spot_handles(run, [snap.time for snap, _ in snaps])
    locate = DrySpotLocator(run)
    layout = snapshot_layout(len(snaps), _padded_aspect(run), [h.get_label() for h in handles])
    fig.set_size_inches(*layout.size)
    axes = [fig.add_axes(rect) for rect in layout.panels]
    for ax, (snap, frac), panel in zip(axes, snaps, panels):
        mold_axes(ax, run.mold)
        draw_mold(ax, run.mold)
        panel["dry_spots"] = draw_dry_spots_on_snapshot(ax, run, locate, snap.time)
        ax.set_title(f"t = {fmt_time(snap.time)} s, {100 * frac:.0f} % filled", fontsize=10)
    fig.colorbar(ScalarMappable(norm, cmap), cax=fig.add_axes(layout.colorbar),
                 label="resin pressure (kPa)")
    fig.legend(handles=handles, loc="center", bbox_to_anchor=(0.5, layout.legend_y),
               ncol=layout.legend_columns, frameon=False, fontsize=9)
    fig.suptitle(f"{title}: resin distribution", fontsize=12,
                 y=1.0 - 0.3 / layout.size[1], va="center")

    fig.canvas.draw()  # lay out first, so that a dot can be one particle spacing wide
    dx = run.spacing
    for ax, (snap, _), panel in zip(axes, snaps, panels):
        size = (0.95 * dx * points_per_metre(ax, fig)) ** 2
        wall, resin = snap.of_kind(WALL), snap.of_kind(RESIN)
        drawn = ax.scatter(snap.x[wall] * CM, snap.y[wall] * CM, s=size, c=WALL_PARTICLE_COLOUR,
                           marker="o", linewidths=0, zorder=1)
        panel["wall_particles"] = len(drawn.get_offsets())
        colours = ({"c": snap["pressure"][resin] * KPA, "cmap": cmap, "norm": norm}
                   if "pressure" in snap.arrays else {"color": cmap(0.6)})
        drawn = ax.scatter(snap.x[resin] * CM, snap.y[resin] * CM, s=size, marker="o",
                           linewidths=0, zorder=2, **colours)
        panel["resin_particles"] = len(drawn.get_offsets())
    return save(fig, path)


def plot_wetted_fraction(run: RunData, path: Path, title: str, notes: list[str],
                         record: dict) -> Path:
    t, f = run.time, run.filled_fraction
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    plot_series(ax, record, "filled_fraction", t, 100 * f,
                drawn_from(run.series_path.name, "filled_fraction", 100.0), color="#1f77b4", lw=1.8,
                label="SPH filled fraction")
    t_lb = run.fill_time_lower_bound()
    tmax = float(np.nanmax(t)) if np.isfinite(t).any() else 1.0
    if t_lb:
        tl = np.linspace(0.0, tmax, 200)
        plot_series(ax, record, "U w / A slope", tl, 100 * np.minimum(tl / t_lb, 1.0),
                    color="black", lw=1.0, ls="--",
                    label=f"U w / A slope (A / U w = {fmt_time(t_lb)} s)")
    else:
        notes.append(f"{run.path}: no fill_time_lower_bound_s and no gate velocities: "
                     "analytic line left out")
    t_vent = run.first_vent_contact_time()
    if t_vent is not None:
        add_marker(record, "first_vent_contact", t_vent)
        ax.axvline(t_vent, color="#1f4fd6", ls="--", lw=1.0,
                   label=f"first vent contact, t = {fmt_time(t_vent)} s")
    for name, t_closed in run.vent_closings():
        add_marker(record, "vent_closed", t_closed, details={"vent": name})
        ax.axvline(t_closed, color="#1f4fd6", ls=":", lw=1.2,
                   label=f"vent {name} closed, t = {fmt_time(t_closed)} s")
    marks = run.time_to_fraction()
    for (k, v), marker in zip(marks.items(), "osD^vP*"):
        plot_marker(ax, record, "time_to_fraction", v, 100 * k, {"fraction": k}, ls="",
                    marker=marker, ms=6, color="#d62728", zorder=5, clip_on=False,
                    label=f"{100 * k:g} % filled at t = {fmt_time(v)} s")
    ax.set_xlim(0, tmax)
    top = [float(np.nanmax(100 * f, initial=0.0))] + [100 * k for k in marks]
    if t_lb:
        top.append(100 * min(tmax / t_lb, 1.0))
    ax.set_ylim(0, min(105.0, max(5.0, 1.12 * max(top))))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("filled fraction of the cavity (%)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    status = run.summary.get("status")
    ax.set_title(f"{title}: wetted fraction" + (f" (status: {status})" if status else ""))
    return save(fig, path)


def plot_gate_pressure(run: RunData, path: Path, title: str, notes: list[str],
                       record: dict) -> Path | None:
    gates = run.gate_pressures()
    if not gates:
        notes.append(f"{run.path}: no p_<gate>_Pa columns in timeseries.csv: skipped {path.name}")
        return None
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    for name, p in gates:
        plot_series(ax, record, name, run.time, p * KPA,
                    drawn_from(run.series_path.name, pressure_column(name), KPA), lw=1.6,
                    label=name)
    ax.set_xlim(0, float(np.nanmax(run.time)))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("gate pressure relative to ambient (kPa)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9, title="gate", title_fontsize=9)
    ax.set_title(f"{title}: gate pressure")
    return save(fig, path)


def plot_sensors(run: RunData, path: Path, title: str, notes: list[str],
                 record: dict) -> Path | None:
    """Each sensor's pressure against time, with a marker where resin first reached it."""
    if run.sensor_series is None:
        return None  # a case without [[sensor]] tables: nothing to say
    sensors = run.sensor_pressures()
    if not sensors:
        notes.append(f"{run.sensor_path}: no p_<sensor>_Pa columns: skipped {path.name}")
        return None
    t = run.sensor_time
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    wetted = False
    for k, (name, p) in enumerate(sensors):
        colour = RUN_COLOURS[k % len(RUN_COLOURS)]
        t_wet = run.sensor_first_wet(name)
        when = "never wetted" if t_wet is None else f"wet at t = {fmt_time(t_wet)} s"
        plot_series(ax, record, name, t, p * KPA,
                    drawn_from(run.sensor_path.name, pressure_column(name), KPA), color=colour,
                    lw=1.6, label=f"{name}: {when}")
        if t_wet is not None:
            wetted = True
            plot_marker(ax, record, "first_wet", t_wet, _pressure_at(t, p, t_wet) * KPA,
                        {"sensor": name}, ls="", marker="o", ms=6, color=colour, mec="black",
                        mew=0.8, zorder=5, clip_on=False)
    handles, _ = ax.get_legend_handles_labels()
    if wetted:
        handles.append(Line2D([], [], ls="", marker="o", ms=6, color="white", mec="black",
                              mew=0.8, label="first wetted"))
    ax.set_xlim(0, float(np.nanmax(t)) if np.isfinite(t).any() else 1.0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("pressure at the sensor relative to ambient (kPa)")
    ax.grid(alpha=0.3)
    ax.legend(handles=handles, loc="best", fontsize=9, title="sensor", title_fontsize=9)
    ax.set_title(f"{title}: sensor pressure")
    return save(fig, path)


def _pressure_at(t: np.ndarray, p: np.ndarray, when: float) -> float:
    """p at time `when`, interpolated between its finite samples (the nearest one outside
    them); 0 (ambient, the front's pressure) when it has none."""
    ok = np.isfinite(t) & np.isfinite(p)
    return float(np.interp(when, t[ok], p[ok])) if ok.any() else 0.0


def contour_levels(tmax: float, nbins: int = 8) -> np.ndarray:
    """Regular fill-time contour levels in (0, tmax), none hugging tmax (the last wetting)."""
    levels = MaxNLocator(nbins=nbins, steps=[1, 2, 2.5, 5, 10]).tick_values(0.0, tmax)
    step = levels[1] - levels[0] if levels.size > 1 else tmax
    return levels[(levels > 0) & (levels < tmax - 0.25 * step)]


def plot_fill_time_map(run: RunData, path: Path, title: str, notes: list[str],
                       record: dict) -> Path | None:
    nodes = run.fill_time
    if nodes is None:
        notes.append(f"no fill_time.csv in {run.path}: skipped {path.name}")
        return None
    if nodes.x.size == 0:
        notes.append(f"{nodes.path} has no nodes: skipped {path.name}")
        return None
    aspect = mold_aspect(run.mold)
    width = 8.0 if aspect >= 1 else 6.0
    fig, ax = plt.subplots(figsize=(width, (width - 1.7) / aspect + 1.7), layout="constrained")
    mold_axes(ax, run.mold)
    wet = nodes.wetted
    tmax = float(np.max(nodes.t[wet])) if wet.any() else 1.0
    norm = Normalize(0.0, tmax if tmax > 0 else 1.0)
    levels = contour_levels(tmax) if wet.any() else np.array([])
    lm = None
    try:
        lm = lattice_map(nodes.x, nodes.y, nodes.t, run.spacing)
        xe, ye = lm.edges()
        shown = np.ma.masked_invalid(lm.t)
        mesh = ax.pcolormesh(xe * CM, ye * CM, shown, cmap="viridis", norm=norm, shading="flat",
                             zorder=0)
        record.update(drawn_as="lattice", nodes=int(lm.node.sum()),
                      wetted_nodes=int(shown.count()), dry_nodes=int(lm.dry.sum()),
                      fill_time_range_s=value_range(shown.compressed()))
        if lm.dry.any():
            ax.pcolormesh(xe * CM, ye * CM, np.ma.masked_where(~lm.dry, lm.dry.astype(float)),
                          cmap=ListedColormap([DRY_COLOUR]), shading="flat", zorder=0)
        if levels.size:
            closed = lm.with_dry_as(dry_time(lm, run.final_time())).t
            cs = ax.contour(lm.xc * CM, lm.yc * CM, np.ma.masked_invalid(closed), levels=levels,
                            colors="white", linewidths=0.8, zorder=2)
            ax.clabel(cs, fmt=lambda v: f"{v:g} s", fontsize=7, inline=True)
    except NotALatticeError as e:
        notes.append(f"{nodes.path}: {e}; drawn on a triangulation instead")
        mesh = _triangulated_map(ax, run, nodes, norm, levels, record)
    record["contour_levels_s"] = levels
    fig.colorbar(mesh, cax=ax.inset_axes([1.03, 0.0, 0.025, 1.0]), label="fill time (s)")
    handles = draw_mold(ax, run.mold)
    handles += draw_closed_vents(ax, run.mold, run.vent_closings())
    n_dry = int((~wet).sum())
    end_text = f" by t = {fmt_time(run.final_time())} s"
    if n_dry:
        # Not a dry spot: those are the air the solver found trapped (summary.json's dry_spots, drawn
        # next). A filled run stops at its fill threshold with corners by the vents still unwetted.
        filled = run.summary.get("status") == "filled"
        handles.append(Patch(color=DRY_COLOUR, label="not wetted when the run stopped" if filled
                             else f"not wetted{end_text} (end of run)"))
    spot_handles, record["dry_spots"] = draw_dry_spots_on_map(ax, run, lm, notes)
    handles += spot_handles
    record["legend"] = [h.get_label() for h in handles]
    # The legend goes below the axes, in a band the layout keeps free for it.
    ncol = legend_columns([h.get_label() for h in handles], width - 0.6)
    band = 0.25 * math.ceil(len(handles) / ncol) + 0.2  # inches
    fig.set_size_inches(width, fig.get_figheight() + band)
    fig.get_layout_engine().set(rect=(0.0, band / fig.get_figheight(), 1.0,
                                      1.0 - band / fig.get_figheight()))
    fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=ncol,
               frameon=False, fontsize=9)
    ax.set_title(f"{title}: fill time\n{n_dry} of {nodes.x.size} nodes never wetted{end_text}",
                 fontsize=11)
    return save(fig, path)


def _triangulated_map(ax, run, nodes, norm, levels, record: dict):
    """Fallback for nodes off a lattice: a Delaunay triangulation without long triangles."""
    from matplotlib.tri import Triangulation
    x, y = nodes.x * CM, nodes.y * CM
    tri = Triangulation(x, y)
    dx = run.spacing * CM
    pts = np.column_stack([x, y])[tri.triangles]
    edges = np.linalg.norm(pts - np.roll(pts, 1, axis=1), axis=2).max(axis=1)
    wet = nodes.wetted
    tri.set_mask((edges > 1.5 * math.sqrt(2) * dx) | ~wet[tri.triangles].all(axis=1))
    t = np.where(wet, nodes.t, 0.0)
    mesh = ax.tripcolor(tri, t, cmap="viridis", norm=norm, shading="gouraud", zorder=0)
    record.update(drawn_as="triangulation", nodes=int(t.size), wetted_nodes=int(wet.sum()),
                  dry_nodes=int((~wet).sum()), fill_time_range_s=value_range(t[wet]))
    if levels.size:
        cs = ax.tricontour(tri, t, levels=levels, colors="white", linewidths=0.8, zorder=2)
        ax.clabel(cs, fmt=lambda v: f"{v:g} s", fontsize=7, inline=True)
    ax.scatter(x[~wet], y[~wet], s=10, c=DRY_COLOUR, linewidths=0, zorder=1)
    return mesh


def plot_run(run: RunData, fig_dir: Path, title: str | None = None) -> tuple[list[Path], list[str]]:
    """Every single-run figure into fig_dir, then manifest.json of what they show. Returns (files
    written, notes)."""
    title = title or run.name
    notes: list[str] = []
    written, figures = [], {}
    for name, fn in (("snapshots.png", plot_snapshots), ("wetted_fraction.png",
                                                          plot_wetted_fraction),
                     ("gate_pressure.png", plot_gate_pressure),
                     ("sensors.png", plot_sensors),
                     ("fill_time_map.png", plot_fill_time_map)):
        record: dict = {}
        out = fn(run, fig_dir / name, title, notes, record)
        if out is not None:
            written.append(out)
            figures[name] = record
    written.append(write_manifest(fig_dir, figures, run=str(run.path)))
    return written, notes
