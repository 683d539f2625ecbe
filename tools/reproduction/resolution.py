"""The resolution study: case 1 at 0.05 m/s with dx = 1 mm against dx = 1 mm / sqrt(2) (twice the
particles) at t = 1.0 s. The paper: doubling the particles changes the velocity and pressure fields
by less than 3 %.

Two measures of the field difference:
- pointwise: the fine run's resin pressure and velocity interpolated onto each resin particle of
  the coarse run by a Shepard (normalised Wendland C2) average of the fine particles within
  1.5 coarse spacings, against the coarse particle's own value;
- smoothed: both runs' resin particles averaged into the cells of a 2 mm grid, cell against cell
  (cells holding particles of both runs).
Both are relative L2 norms, ||fine - coarse|| / ||coarse||, over the coarse run's resin."""
from __future__ import annotations

import math

import numpy as np
from matplotlib.colors import Normalize, TwoSlopeNorm

from lcmsph_figures.drawing import CM, KPA, draw_mold, mold_axes, plt, save
from lcmsph_figures.vtp import RESIN

from .markdown import Check, Reading, not_run, pct, verdict

COARSE, FINE = "case1_u005", "case1_u005_fine"
AT_TIME = 1.0  # s
TOLERANCE = 0.03
SHEPARD_RADIUS = 1.5  # coarse spacings
GRID_CELL = 2e-3  # m, at least two coarse spacings (grid_cell)
GATE_FIT_WINDOW = 0.2  # s: the gate pressure at AT_TIME from a line fitted over the last 0.2 s


def snapshot_near(run, t):
    frames = run.snapshots()
    if not frames:
        return None
    times = [f.time if math.isfinite(f.time) else run.load_snapshot(f).time for f in frames]
    k = int(np.argmin([abs(x - t) for x in times]))
    return run.load_snapshot(frames[k])


def resin_fields(snap):
    """(xy (n, 2) m, pressure (n,) Pa, velocity (n, 2) m/s) of the resin particles."""
    r = snap.of_kind(RESIN)
    return (np.column_stack([snap.x[r], snap.y[r]]), snap["pressure"][r].astype(float),
            snap["velocity"][r][:, :2].astype(float))


def shepard_onto(targets, sources, values, radius):
    """Normalised Wendland C2 average of `values` at the sources within `radius` of each target;
    (values at the targets, mask of the targets with at least one source)."""
    values = values.reshape(len(sources), -1)
    out = np.zeros((len(targets), values.shape[1]))
    wsum = np.zeros(len(targets))
    for start in range(0, len(targets), 512):
        tgt = targets[start:start + 512]
        d = np.hypot(tgt[:, None, 0] - sources[None, :, 0], tgt[:, None, 1] - sources[None, :, 1])
        q = np.minimum(d / radius, 1.0)
        w = (1.0 - q) ** 4 * (1.0 + 4.0 * q)
        wsum[start:start + 512] = w.sum(axis=1)
        out[start:start + 512] = w @ values
    ok = wsum > 0
    out[ok] /= wsum[ok, None]
    return out, ok


def nearest_neighbour_distances(xy) -> np.ndarray:
    """Distance from each point to its nearest other point."""
    nearest = np.full(len(xy), np.inf)
    for start in range(0, len(xy), 512):
        block = xy[start:start + 512]
        d = np.hypot(block[:, None, 0] - xy[None, :, 0], block[:, None, 1] - xy[None, :, 1])
        d[np.arange(len(block)), np.arange(start, start + len(block))] = np.inf
        nearest[start:start + 512] = d.min(axis=1)
    return nearest


def particle_spacing_stats(run, t) -> dict | None:
    """Nearest-neighbour distances of the resin particles at the snapshot nearest t, in particle
    spacings: median and 5th percentile (1 on a square lattice), and the snapshot's time."""
    snap = snapshot_near(run, t)
    if snap is None:
        return None
    xy = resin_fields(snap)[0]
    if len(xy) < 2:
        return None
    nn = nearest_neighbour_distances(xy) / run.spacing
    return {"median": float(np.median(nn)), "p5": float(np.percentile(nn, 5)), "t": float(snap.time)}


def relative_l2(values, reference) -> float:
    return float(np.linalg.norm(values - reference) / np.linalg.norm(reference))


def cell_means(xy, values, origin, cell, shape):
    """Mean of `values` (n, k) per grid cell; (means (ny, nx, k), particle count (ny, nx))."""
    values = values.reshape(len(xy), -1)
    i = np.floor((xy[:, 0] - origin[0]) / cell).astype(int)
    j = np.floor((xy[:, 1] - origin[1]) / cell).astype(int)
    ok = (i >= 0) & (i < shape[1]) & (j >= 0) & (j < shape[0])
    flat = j[ok] * shape[1] + i[ok]
    count = np.bincount(flat, minlength=shape[0] * shape[1]).astype(float)
    sums = np.stack([np.bincount(flat, weights=values[ok, c], minlength=count.size)
                     for c in range(values.shape[1])], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        means = sums / count[:, None]
    return means.reshape(shape[0], shape[1], -1), count.reshape(shape)


SWEEP_RADII = (2e-3, 3e-3, 4e-3)  # m


def smoothing_sweep(xc, pc, vc, xf, pf, vf) -> list[dict]:
    """The relative L2 differences after smoothing both runs alike: each run's pressure and
    velocity Shepard-averaged (Wendland C2) onto the coarse run's resin particles over a radius
    R, for R in SWEEP_RADII. A difference that shrinks as R grows is particle noise; one that
    stays is a difference between the fields."""
    out = []
    for radius in SWEEP_RADII:
        a, _ = shepard_onto(xc, xc, np.column_stack([pc, vc]), radius)
        b, ok = shepard_onto(xc, xf, np.column_stack([pf, vf]), radius)
        out.append({"radius_m": radius, "pressure": relative_l2(b[ok, 0], a[ok, 0]),
                    "velocity": relative_l2(b[ok, 1:], a[ok, 1:])})
    return out


def grid_cell(dx_coarse):
    """The smoothing grid's cell: 2 mm, or two coarse spacings if that is more (a cell should
    hold several particles of the coarse run)."""
    return max(GRID_CELL, 2.0 * dx_coarse)


def gate_pressure_at(run, t):
    """The gate pressure at t from a least-squares line over [t - 0.2 s, t] (the particle noise of
    a single output row is a few hundred Pa)."""
    _, p = run.gate_pressures()[0]
    sel = (run.time >= t - GATE_FIT_WINDOW) & (run.time <= t + 1e-9) & np.isfinite(p)
    if sel.sum() < 3:
        return None
    a, b = np.polyfit(run.time[sel] - t, p[sel], 1)
    return float(b)


def wetted_fraction_at(run, t):
    """filled_fraction_mean of the output interval ending nearest t."""
    k = int(np.argmin(np.abs(run.time - t)))
    return float(run.series["filled_fraction_mean"][k])


def resolution_comparison(coarse, fine, t=AT_TIME) -> dict | None:
    sc, sf = snapshot_near(coarse, t), snapshot_near(fine, t)
    if sc is None or sf is None:
        return None
    xc, pc, vc = resin_fields(sc)
    xf, pf, vf = resin_fields(sf)
    dx = coarse.spacing
    interp, ok = shepard_onto(xc, xf, np.column_stack([pf, vf]), SHEPARD_RADIUS * dx)
    point = {"pressure": relative_l2(interp[ok, 0], pc[ok]),
             "velocity": relative_l2(interp[ok, 1:], vc[ok]), "particles": int(ok.sum()),
             "of": int(len(xc))}
    cell = grid_cell(dx)
    xmin, xmax, ymin, ymax = coarse.mold.bbox()
    shape = (math.ceil((ymax - ymin) / cell - 1e-9), math.ceil((xmax - xmin) / cell - 1e-9))
    origin = (xmin, ymin)
    gc, nc = cell_means(xc, np.column_stack([pc, vc]), origin, cell, shape)
    gf, nf = cell_means(xf, np.column_stack([pf, vf]), origin, cell, shape)
    both = (nc > 0) & (nf > 0)
    grid = {"pressure": relative_l2(gf[both][:, 0], gc[both][:, 0]),
            "velocity": relative_l2(gf[both][:, 1:], gc[both][:, 1:]), "cells": int(both.sum()),
            "cells_one_run_only": int(((nc > 0) ^ (nf > 0)).sum())}
    p_c, p_f = gate_pressure_at(coarse, t), gate_pressure_at(fine, t)
    a_c, a_f = wetted_fraction_at(coarse, t), wetted_fraction_at(fine, t)
    pc_dev = pc - shepard_onto(xc, xc, pc, 2.5 * dx)[0][:, 0]
    return {"t_coarse": sc.time, "t_fine": sf.time, "dx_coarse": dx, "dx_fine": fine.spacing,
            "cell": cell, "spacing_stats": particle_spacing_stats(coarse, t),
            "sweep": smoothing_sweep(xc, pc, vc, xf, pf, vf),
            "mean_pressure": {"coarse_Pa": float(pc.mean()), "fine_Pa": float(pf.mean())},
            "pressure_noise": {"rms_Pa": float(np.sqrt(np.mean(pc_dev ** 2))),
                               "rms_field_Pa": float(np.sqrt(np.mean(pc ** 2)))},
            "pointwise": point, "grid": grid,
            "gate_pressure": {"coarse_Pa": p_c, "fine_Pa": p_f,
                              "rel": abs(p_f - p_c) / abs(p_c) if p_c and p_f is not None else None},
            "wetted": {"coarse": a_c, "fine": a_f, "rel": abs(a_f - a_c) / a_c if a_c else None},
            "_grids": (origin, shape, gc, gf, both, nc, nf)}


def plot_fields(coarse, result, path):
    """Pressure and speed on the 2 mm grid for both runs and their difference."""
    origin, shape, gc, gf, both, nc, nf = result["_grids"]
    cell = result["cell"]
    xe = (origin[0] + cell * np.arange(shape[1] + 1)) * CM
    ye = (origin[1] + cell * np.arange(shape[0] + 1)) * CM
    speed_c = np.hypot(gc[..., 1], gc[..., 2])
    speed_f = np.hypot(gf[..., 1], gf[..., 2])
    rows = [("pressure", "kPa", gc[..., 0] * KPA, gf[..., 0] * KPA),
            ("speed |v|", "mm/s", speed_c * 1e3, speed_f * 1e3)]
    fig, axes = plt.subplots(2, 3, figsize=(15.0, 5.6), layout="constrained")
    for (name, unit, a, b), axrow in zip(rows, axes):
        a = np.where(nc > 0, a, np.nan)
        b = np.where(nf > 0, b, np.nan)
        hi = float(np.nanpercentile(np.concatenate([a[np.isfinite(a)], b[np.isfinite(b)]]), 99))
        norm = Normalize(min(0.0, float(np.nanmin(a))), hi)
        diff = np.where(both, b - a, np.nan)
        lim = float(np.nanpercentile(np.abs(diff), 99)) or 1.0
        for ax, field, title, kw in (
                (axrow[0], a, f"{name}, dx = {result['dx_coarse'] * 1e3:.3g} mm", {"norm": norm}),
                (axrow[1], b, f"{name}, dx = {result['dx_fine'] * 1e3:.3g} mm", {"norm": norm}),
                (axrow[2], diff, f"{name}: fine - coarse",
                 {"norm": TwoSlopeNorm(0.0, -lim, lim), "cmap": "RdBu_r"})):
            mesh = ax.pcolormesh(xe, ye, np.ma.masked_invalid(field), shading="flat",
                                 **({"cmap": "viridis"} | kw))
            mold_axes(ax, coarse.mold)
            draw_mold(ax, coarse.mold, openings=True)
            ax.set_title(title, fontsize=10)
            fig.colorbar(mesh, ax=ax, label=unit, shrink=0.85)
    u = coarse.mold.gates[0].velocity
    fig.suptitle(f"Resolution: case 1 at {u:g} m/s, t = {result['t_coarse']:.2f} s, resin "
                 f"particles averaged on a {cell * 1e3:g} mm grid", fontsize=11)
    return save(fig, path)


def resolution_checks(runs) -> tuple[list[Check], dict | None]:
    names = [("pressure field", "pressure"), ("velocity field", "velocity")]
    expected = f"< {100 * TOLERANCE:g} %"
    missing = runs.missing(COARSE, FINE)
    if missing:
        return ([not_run(f"resolution: {n}, relative L2 (2 mm grid; pointwise shown)", expected, missing)
                 for n, _ in names]
                + [not_run("resolution: gate pressure at 1.0 s", expected, missing),
                   not_run("resolution: wetted area at 1.0 s", expected, missing)], None)
    result = resolution_comparison(runs.finished(COARSE), runs.finished(FINE))
    if result is None:
        return [Check("resolution", "no snapshots", expected, "FAIL")], None
    out = []
    for label, key in names:
        g, p = result["grid"][key], result["pointwise"][key]
        out.append(Check(f"resolution: {label}, relative L2 at t = {result['t_coarse']:.2f} s "
                         f"(check: {result['cell'] * 1e3:g} mm grid)",
                         f"{result['cell'] * 1e3:g} mm grid {pct(g)}; pointwise (Shepard) {pct(p)}",
                         expected, verdict(g < TOLERANCE), Reading.RESOLUTION_FIELDS))
    gp = result["gate_pressure"]
    out.append(Check("resolution: gate pressure at 1.0 s (line fit over the last 0.2 s)",
                     f"{pct(gp['rel'])} ({gp['coarse_Pa'] * KPA:.2f} vs {gp['fine_Pa'] * KPA:.2f} kPa)",
                     expected, verdict(gp["rel"] is not None and gp["rel"] < TOLERANCE)))
    w = result["wetted"]
    out.append(Check("resolution: wetted area at 1.0 s (filled_fraction_mean)",
                     f"{pct(w['rel'], 3)} ({pct(w['coarse'])} vs {pct(w['fine'])})", expected,
                     verdict(w["rel"] is not None and w["rel"] < TOLERANCE)))
    return out, result
