"""Figures of a run on a 3D part (simulation.dimension = 3), drawn with matplotlib's 3D axes on the
Agg backend (no display needed; ParaView or VTK's Python would add a dependency for what four
figures need): the part's surface coloured where the resin has reached it at several times, the
fill-time map on the surface, the filled fraction and the gate pressures.

    from lcmsph_figures.part_figures import is_part_run, plot_part_run
    if is_part_run(path): written, notes = plot_part_run(path, fig_dir, title)

Read from what `lcmsph run` wrote: timeseries.csv (the 3D columns), summary.json and
surface_fill_time.json (the surface's vertices and triangles, and each vertex's fill time). Every
problem with a file raises RunDataError naming it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .drawing import fmt_time, save
from .manifest import add_marker, drawn_from, plot_series, value_range, write_manifest
from .run_data import RunDataError, _read_json_object, read_csv_columns

SURFACE_FILE = "surface_fill_time.json"
MM = 1e3
KPA = 1e-3
RESIN, DRY = "#d95f02", "#c9ccd1"


def is_part_run(path: Path) -> bool:
    return (Path(path) / SURFACE_FILE).is_file() and not (Path(path) / "geometry.json").is_file()


def read_surface(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertices in m (n, 3), triangles (m, 3), fill time per vertex in s, nan where never)."""
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise RunDataError(f"{path}: not readable as JSON ({e})") from None
    if not isinstance(doc, dict) or doc.get("format") != "lcmsph-surface-fill-time":
        raise RunDataError(f"{path}: not an lcmsph surface fill-time file")
    try:
        vertices = np.asarray(doc["vertices_m"], dtype=float).reshape(-1, 3)
        triangles = np.asarray(doc["triangles"], dtype=int).reshape(-1, 3)
        times = np.array([math.nan if t is None else float(t) for t in doc["fill_time_s"]])
    except (KeyError, TypeError, ValueError) as e:
        raise RunDataError(f"{path}: malformed ({e})") from None
    if len(times) != len(vertices) or (triangles.size and (triangles.min() < 0 or triangles.max() >= len(vertices))):
        raise RunDataError(f"{path}: its triangles or fill times do not match its {len(vertices)} vertices")
    return vertices, triangles, times


def view_from(vertices: np.ndarray, triangles: np.ndarray, wet: np.ndarray) -> tuple[float, float]:
    """(elevation, azimuth) looking at the wetted side: from below when the wetted area facing down is
    over twice that facing up (a port on a floor), from above otherwise."""
    corners = vertices[triangles[wet]] if wet.any() else vertices[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])  # twice the areas
    areas = np.linalg.norm(normals, axis=1)
    nz = normals[:, 2] / np.where(areas > 0, areas, 1.0)
    up, down = areas[nz > 0.3].sum(), areas[nz < -0.3].sum()
    return (-28.0 if down > 2.0 * up else 28.0), -58.0


def _surface_axes(fig, position, vertices: np.ndarray, view=(28.0, -58.0)):
    ax = fig.add_subplot(*position, projection="3d")
    lo, hi = vertices.min(axis=0) * MM, vertices.max(axis=0) * MM
    span = np.maximum(hi - lo, 1e-9)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(span))
    ax.view_init(elev=view[0], azim=view[1])
    ax.set_xlabel("x (mm)", fontsize=8)
    ax.set_ylabel("y (mm)", fontsize=8)
    ax.set_zlabel("z (mm)", fontsize=8)
    ax.tick_params(labelsize=7)
    return ax


def _draw_surface(ax, vertices: np.ndarray, triangles: np.ndarray, colours) -> None:
    """The triangles in their colours, each darkened by its angle to a light from the viewer's upper
    left (Debian's matplotlib 3.6 has no shading of its own for a Poly3DCollection)."""
    corners = vertices[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    normals = normals / np.where(lengths > 0, lengths, 1.0)[:, None]
    light = np.array([-0.4, -0.5, 0.77])
    light /= np.linalg.norm(light)
    shade = 0.55 + 0.45 * np.abs(normals @ light)
    rgba = np.array(np.broadcast_to(colours, (len(triangles), 4)), dtype=float)
    rgba[:, :3] *= shade[:, None]
    ax.add_collection3d(Poly3DCollection(corners * MM, facecolors=rgba, edgecolors="none", linewidths=0.0))


def plot_surface_resin(vertices, triangles, times, t_series, fractions, path: Path, title: str,
                       record: dict) -> Path:
    """The surface at four times: where the resin has reached (a triangle whose three vertices it
    reached by then) against dry."""
    end = float(np.nanmax(t_series)) if np.isfinite(t_series).any() else 0.0
    moments = [end * k / 4.0 for k in (1, 2, 3, 4)]
    fig = plt.figure(figsize=(10.0, 8.0), layout="constrained")
    triangle_time = np.nanmax(np.where(np.isnan(times[triangles]), np.inf, times[triangles]), axis=1)
    view = view_from(vertices, triangles, triangle_time <= end)
    panels = []
    for k, t in enumerate(moments):
        ax = _surface_axes(fig, (2, 2, k + 1), vertices, view)
        wet = triangle_time <= t
        _draw_surface(ax, vertices, triangles, np.where(wet[:, None], matplotlib.colors.to_rgba(RESIN),
                                                       matplotlib.colors.to_rgba(DRY)))
        filled = float(np.interp(t, t_series, fractions)) if len(t_series) else math.nan
        ax.set_title(f"t = {fmt_time(t)} s, {100 * filled:.0f} % filled", fontsize=10)
        panels.append({"time_s": t, "wet_triangles": int(wet.sum()), "triangles": int(len(triangles))})
    record["panels"] = panels
    fig.suptitle(f"{title}: the resin on the part's surface (orange: reached)")
    return save(fig, path)


def plot_surface_fill_time(vertices, triangles, times, path: Path, title: str, record: dict) -> Path:
    """The fill-time map on the surface: each triangle coloured by the mean of its vertices' times
    (grey where the resin never came)."""
    tri_times = times[triangles]
    mean = np.where(np.isnan(tri_times).any(axis=1), np.nan, np.nanmean(np.where(np.isnan(tri_times), 0, tri_times), axis=1))
    finite = np.isfinite(mean)
    top = float(mean[finite].max()) if finite.any() else 1.0
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=top if top > 0 else 1.0)
    cmap = matplotlib.colormaps["viridis"]
    colours = np.where(finite[:, None], cmap(norm(np.nan_to_num(mean))), matplotlib.colors.to_rgba(DRY))
    fig = plt.figure(figsize=(9.0, 6.5), layout="constrained")
    ax = _surface_axes(fig, (1, 1, 1), vertices, view_from(vertices, triangles, finite))
    _draw_surface(ax, vertices, triangles, colours)
    bar = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.6, pad=0.08)
    bar.set_label("fill time (s)")
    never = int((~finite).sum())
    record.update({"triangles": int(len(triangles)), "never_reached": never,
                   "fill_time_range_s": value_range(mean)})
    ax.set_title(f"{title}: fill time on the surface" + (f" ({never} triangles never reached)" if never else ""))
    return save(fig, path)


def plot_filled_fraction(series: dict, summary: dict, path: Path, title: str, record: dict) -> Path:
    t, f = series["time_s"], series["filled_fraction"]
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    plot_series(ax, record, "filled_fraction", t, 100 * f, drawn_from("timeseries.csv", "filled_fraction", 100.0),
                color="#1f77b4", lw=1.8, label="filled fraction")
    marks = summary.get("time_to_fraction_s") or {}
    for (k, v), marker in zip(sorted(marks.items()), "osD^"):
        if v is None:
            continue
        add_marker(record, "time_to_fraction", float(v), 100 * float(k), {"fraction": float(k)})
        ax.plot([v], [100 * float(k)], ls="", marker=marker, ms=6, color="#d62728", zorder=5,
                label=f"{100 * float(k):g} % filled at t = {fmt_time(float(v))} s")
    ax.set_xlim(0, float(np.nanmax(t)) if np.isfinite(t).any() else 1.0)
    ax.set_ylim(0, 105)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("filled fraction of the part (%)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    status = summary.get("status")
    ax.set_title(f"{title}: filled fraction" + (f" (status: {status})" if status else ""))
    return save(fig, path)


def plot_gate_pressures(series: dict, columns: list[str], path: Path, title: str, record: dict) -> Path | None:
    gates = [c for c in columns if c.startswith("p_") and c.endswith("_Pa")]
    if not gates:
        return None
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    for c in gates:
        plot_series(ax, record, c[2:-3], series["time_s"], series[c] * KPA, drawn_from("timeseries.csv", c, KPA),
                    lw=1.6, label=c[2:-3])
    ax.set_xlim(0, float(np.nanmax(series["time_s"])))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("gate pressure relative to ambient (kPa)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9, title="gate", title_fontsize=9)
    ax.set_title(f"{title}: gate pressure")
    return save(fig, path)


def plot_part_run(path: Path, fig_dir: Path, title: str | None = None) -> tuple[list[Path], list[str]]:
    """Every figure of a 3D part's run into fig_dir, then manifest.json. Returns (written, notes)."""
    path = Path(path)
    title = title or path.resolve().name
    notes: list[str] = []
    columns, series = read_csv_columns(path / "timeseries.csv", notes)
    for needed in ("time_s", "filled_fraction"):
        if needed not in series:
            raise RunDataError(f"{path / 'timeseries.csv'}: no column {needed}")
    summary = _read_json_object(path / "summary.json") if (path / "summary.json").is_file() else {}
    vertices, triangles, times = read_surface(path / SURFACE_FILE)
    fig_dir.mkdir(parents=True, exist_ok=True)
    written, figures = [], {}
    drawings = (("surface_resin.png", lambda p, r: plot_surface_resin(vertices, triangles, times, series["time_s"],
                                                                       series["filled_fraction"], p, title, r)),
                ("fill_time_surface.png", lambda p, r: plot_surface_fill_time(vertices, triangles, times, p, title, r)),
                ("wetted_fraction.png", lambda p, r: plot_filled_fraction(series, summary, p, title, r)),
                ("gate_pressure.png", lambda p, r: plot_gate_pressures(series, columns, p, title, r)))
    for name, draw in drawings:
        record: dict = {}
        out = draw(fig_dir / name, record)
        if out is not None:
            written.append(out)
            figures[name] = record
    written.append(write_manifest(fig_dir, figures, run=str(path)))
    return written, notes
