"""Overlaying several runs: gate pressure, wetted fraction, and the front shapes at one depth
(the paper's Fig. 7: the fronts when their centre has advanced the same distance below the gate).

`front_comparison` does the numbers (importable, no drawing); `compare_runs` writes the figures,
compare.json (the numbers) and manifest.json (what each figure shows, see manifest.py), prints
nothing, and returns the lines to print and the dict written to compare.json.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D

from .drawing import (CM, GATE_STYLES, KPA, RUN_COLOURS, draw_mold, mold_aspect, mold_axes,
                      plt, save)
from .figures import fmt_time
from .fill_map import (NotALatticeError, centreline_reach, dry_time, front_profile, gate_frame,
                       lattice_map, profile_difference, profile_width, time_at_depth)
from .manifest import drawn_from, jsonable, plot_series, write_json, write_manifest
from .run_data import RunData, pressure_column

DEFAULT_DEPTH_FRACTION = 0.6  # of the distance from the gate to the opposite wall
GATE_PRESSURE = "gate_pressure_compare.png"
WETTED_FRACTION = "wetted_fraction_compare.png"
FRONTS = "front_shapes_compare.png"


def colour(k: int) -> str:
    return RUN_COLOURS[k % len(RUN_COLOURS)]


def default_labels(runs: list[RunData]) -> list[str]:
    """Run directory names, made unique with their parent folder where needed."""
    names = [r.name for r in runs]
    if len(set(names)) == len(names):
        return names
    return [f"{r.path.resolve().parent.name}/{r.name}" for r in runs]


def plot_gate_pressure_compare(runs, labels, path: Path, notes: list[str],
                               record: dict) -> Path | None:
    if not any(r.gate_pressures() for r in runs):
        notes.append(f"no run has gate pressure columns: skipped {path.name}")
        return None
    fig, ax = plt.subplots(figsize=(7.5, 4.8), layout="constrained")
    for k, (run, label) in enumerate(zip(runs, labels)):
        gates = run.gate_pressures()
        for g, (name, p) in enumerate(gates):
            plot_series(ax, record, name, run.time, p * KPA,
                        drawn_from(run.series_path.name, pressure_column(name), KPA), run=label,
                        color=colour(k), ls=GATE_STYLES[g % len(GATE_STYLES)], lw=1.6,
                        label=f"{label}: gate {name}" if len(gates) > 1 else label)
    ax.set_xlim(0, max(float(np.nanmax(r.time)) for r in runs))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("gate pressure relative to ambient (kPa)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    ax.set_title("Gate pressure")
    return save(fig, path)


def plot_wetted_fraction_compare(runs, labels, path: Path, record: dict) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 4.8), layout="constrained")
    top = 5.0
    for k, (run, label) in enumerate(zip(runs, labels)):
        plot_series(ax, record, "filled_fraction", run.time, 100 * run.filled_fraction,
                    drawn_from(run.series_path.name, "filled_fraction", 100.0), run=label,
                    color=colour(k), lw=1.8, label=label)
        top = max(top, float(np.nanmax(100 * run.filled_fraction, initial=0.0)))
        t_lb = run.fill_time_lower_bound()
        if t_lb:
            tl = np.linspace(0.0, float(np.nanmax(run.time)), 100)
            plot_series(ax, record, "U w / A slope", tl, 100 * np.minimum(tl / t_lb, 1.0),
                        run=label, color="black", lw=0.8, ls="--", zorder=3)
    handles, _ = ax.get_legend_handles_labels()
    handles.append(Line2D([], [], color="black", lw=0.8, ls="--", label="U w / A slope (each run)"))
    ax.set_xlim(0, max(float(np.nanmax(r.time)) for r in runs))
    ax.set_ylim(0, min(105.0, 1.12 * top))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("filled fraction of the cavity (%)")
    ax.grid(alpha=0.3)
    ax.legend(handles=handles, loc="lower right", fontsize=9)
    ax.set_title("Wetted fraction")
    return save(fig, path)


def front_comparison(runs: list[RunData], labels: list[str], depth: float | None = None,
                     notes: list[str] | None = None) -> dict | None:
    """Front shapes of the runs when the front's centre is `depth` (m) into the mold from the
    first run's first gate, along the gate's inward normal. Default depth: 60 % of the distance
    from the gate to the opposite wall, or 90 % of the shallowest run's reach if a run does not
    get that far.

    Returns a JSON-ready dict (None if the first run has no gate): depth_m, depth_source, gate,
    gate_centre_m, inward_normal, gate_to_wall_m, and per run: status ("ok", "not reached",
    "no usable fill-time map"), t_star_s (fill time at that depth on the centre line),
    centreline_reach_m, front_width_m (extent along the gate of the defined front), profile
    {u_m along the gate, depth_m of the front} and, against the first run, front_difference_mm
    {max, rms, samples} over the u where both fronts are defined. Unusable maps give nulls and
    a note; every run is compared on the first run's mold, gate and u samples."""
    notes = notes if notes is not None else []
    ref = runs[0]
    if not ref.mold.gates:
        notes.append(f"{ref.path}: no gate, no front comparison")
        return None
    gate = ref.mold.gates[0]
    centre, tangent, normal, wall = gate_frame(ref.mold, gate)
    maps = []
    for run, label in zip(runs, labels):
        lm = None
        if run.fill_time is None:
            notes.append(f"no fill_time.csv in {run.path}: run {label} left out of the fronts")
        elif not run.mold.same_layout(ref.mold):
            notes.append(f"{run.path}: mold differs from {ref.path}: run {label} left out of "
                         "the fronts")
        else:
            try:
                lm = lattice_map(run.fill_time.x, run.fill_time.y, run.fill_time.t,
                                 run.spacing)
            except NotALatticeError as e:
                notes.append(f"{run.fill_time.path}: {e}: run {label} left out of the fronts")
        maps.append(lm)
    reach = [centreline_reach(lm, ref.mold, gate) if lm is not None else None for lm in maps]
    if depth is not None:
        d, source = float(depth), "--depth"
    else:
        d = DEFAULT_DEPTH_FRACTION * wall
        source = f"{100 * DEFAULT_DEPTH_FRACTION:g} % of the distance from the gate to the wall"
        usable = [r for r, lm in zip(reach, maps) if lm is not None and r >= 2 * lm.dx]
        if usable and min(usable) < d:
            d = 0.9 * min(usable)
            source = "90 % of the shallowest run's reach along the gate's centre line"
    out_runs = []
    ref_profile = None
    for k, (run, label, lm, r) in enumerate(zip(runs, labels, maps, reach)):
        entry = {"label": label, "path": str(run.path), "t_star_s": None,
                 "centreline_reach_m": r, "front_width_m": None, "profile": None,
                 "front_difference_mm": None, "status": "no usable fill-time map"}
        if lm is not None:
            entry["status"] = "not reached"
            if r < d:
                notes.append(f"run {label}: the front does not reach depth {d * CM:.3f} cm "
                             f"on the gate's centre line (reaches {r * CM:.3f} cm)")
            else:
                closed = lm.with_dry_as(dry_time(lm, run.final_time()))
                t_star = time_at_depth(closed, ref.mold, gate, d)
                if math.isfinite(t_star):
                    # the first run's u samples for all, so that runs at other spacings compare
                    u, prof = front_profile(closed, ref.mold, gate, t_star,
                                            None if ref_profile is None else ref_profile["u_m"])
                    entry["t_star_s"] = t_star
                    entry["profile"] = {"u_m": u, "depth_m": prof}
                    entry["front_width_m"] = profile_width(u, prof)
                    entry["status"] = "ok"
        if k == 0:
            ref_profile = entry["profile"]
        elif ref_profile is not None and entry["profile"] is not None:
            diff = profile_difference(ref_profile["depth_m"], entry["profile"]["depth_m"])
            entry["front_difference_mm"] = {
                "max": None if diff["max_m"] is None else 1e3 * diff["max_m"],
                "rms": None if diff["rms_m"] is None else 1e3 * diff["rms_m"],
                "samples": diff["samples"]}
        out_runs.append(entry)
    return {"reference": labels[0], "gate": gate.name, "gate_centre_m": centre,
            "inward_normal": normal, "gate_to_wall_m": wall, "depth_m": d,
            "depth_source": source, "runs": out_runs}


def plot_front_shapes(runs, labels, result: dict, path: Path, record: dict) -> Path | None:
    """The fronts fill_time = t* of the runs on the first run's mold (top), and their depth
    below the gate along the gate (bottom: one series per run, u and depth in cm)."""
    ref = runs[0]
    drawn = [(k, e) for k, e in enumerate(result["runs"]) if e["t_star_s"] is not None]
    if not drawn:
        return None
    aspect = mold_aspect(ref.mold)
    width = 8.0
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(width, 0.85 * width / aspect + 4.4),
                                 height_ratios=[0.85 / aspect * width, 3.2],
                                 layout="constrained")
    mold_axes(ax, ref.mold)
    draw_mold(ax, ref.mold)
    c, n, d = np.asarray(result["gate_centre_m"]), np.asarray(result["inward_normal"]), \
        result["depth_m"]
    p = c + d * n
    ax.plot([c[0] * CM, p[0] * CM], [c[1] * CM, p[1] * CM], color="grey", lw=1.0, ls="-.",
            zorder=2)
    ax.plot([p[0] * CM], [p[1] * CM], marker="x", color="black", ms=7, zorder=6)
    for k, e in drawn:
        run = runs[k]
        lm = lattice_map(run.fill_time.x, run.fill_time.y, run.fill_time.t, run.spacing)
        closed = lm.with_dry_as(dry_time(lm, run.final_time()))
        ax.contour(lm.xc * CM, lm.yc * CM, np.ma.masked_invalid(closed.t),
                   levels=[e["t_star_s"]], colors=[colour(k)], linewidths=1.8, zorder=4)
        record.setdefault("fronts", []).append({"run": e["label"], "t_star_s": e["t_star_s"]})
        u, prof = e["profile"]["u_m"], e["profile"]["depth_m"]
        plot_series(bx, record, "front depth", u * CM, prof * CM, run=e["label"], color=colour(k),
                    lw=1.6, label=f"{e['label']}: t* = {fmt_time(e['t_star_s'])} s")
    ax.set_title(f"Fronts when their centre is {d * CM:.2f} cm into the mold from gate "
                 f"'{result['gate']}'\n(x: that point on the gate's centre line; red: gates, "
                 "blue: vents)", fontsize=10)
    bx.axhline(d * CM, color="grey", lw=0.8, ls=":", label=f"depth {d * CM:.2f} cm")
    bx.invert_yaxis()
    bx.set_xlabel(f"position along gate '{result['gate']}' from its centre (cm)")
    bx.set_ylabel("front depth from the gate (cm)")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    bx.set_title("Front depth along the gate's inward normal, against the position along "
                 "the gate", fontsize=10)
    return save(fig, path)


def run_overview(run: RunData, label: str) -> dict:
    pressures = {name: float(np.nanmax(p)) if np.isfinite(p).any() else None
                 for name, p in run.gate_pressures()}
    return {"label": label, "path": str(run.path), "status": run.summary.get("status"),
            "final_time_s": float(np.nanmax(run.time)),
            "final_filled_fraction": float(run.filled_fraction[-1]),
            "fill_time_lower_bound_s": run.fill_time_lower_bound(),
            "time_to_fraction_s": {f"{k:g}": v for k, v in run.time_to_fraction().items()},
            "max_gate_pressure_Pa": pressures}


def front_lines(front: dict) -> list[str]:
    """The front comparison in words: its depth, each run's t* and width, and the shape
    differences against the first run."""
    d = front["depth_m"]
    lines = [f"front comparison depth: {d * CM:.2f} cm from gate '{front['gate']}' along its "
             f"inward normal ({front['depth_source']})"]
    for e in front["runs"]:
        t, width = e["t_star_s"], e["front_width_m"]
        lines.append(f"{e['label']}: front at depth {d * CM:.2f} cm: t* = "
                     + (f"{t:.4g} s" if t is not None else e["status"])
                     + (f", front width along the gate {width * CM:.2f} cm"
                        if width is not None else ""))
    for e in front["runs"][1:]:
        diff = e["front_difference_mm"]
        lines.append(f"{e['label']}: front shape difference vs {front['reference']}: "
                     + (f"max {diff['max']:.2f} mm, rms {diff['rms']:.2f} mm ({diff['samples']} "
                        "samples)" if diff and diff["max"] is not None else "n/a"))
    return lines


def compare_runs(runs: list[RunData], labels: list[str], fig_dir: Path,
                 depth: float | None = None) -> tuple[list[Path], list[str], list[str], dict]:
    """All comparison figures, compare.json and manifest.json into fig_dir.
    Returns (files written, notes, result lines to print, the compare.json dict)."""
    notes: list[str] = []
    records: dict[str, dict] = {name: {} for name in (GATE_PRESSURE, WETTED_FRACTION, FRONTS)}
    written = [plot_gate_pressure_compare(runs, labels, fig_dir / GATE_PRESSURE, notes,
                                          records[GATE_PRESSURE]),
               plot_wetted_fraction_compare(runs, labels, fig_dir / WETTED_FRACTION,
                                            records[WETTED_FRACTION])]
    overview = [run_overview(r, lab) for r, lab in zip(runs, labels)]
    lines = []
    for o in overview:
        p = ", ".join(f"max p_{g} {v * KPA:.1f} kPa" for g, v in o["max_gate_pressure_Pa"].items()
                      if v is not None)
        lines.append(f"{o['label']}: status {o['status']}, t = {fmt_time(o['final_time_s'])} s, "
                     f"{100 * o['final_filled_fraction']:.1f} % filled" + (f", {p}" if p else ""))
    front = front_comparison(runs, labels, depth, notes)
    if front is not None:
        written.append(plot_front_shapes(runs, labels, front, fig_dir / FRONTS, records[FRONTS]))
        if written[-1] is None:
            notes.append(f"no run has a front at the comparison depth: skipped {FRONTS}")
        lines += front_lines(front)
    written = [p for p in written if p is not None]
    figures = {p.name: records[p.name] for p in written}
    result = {"runs": overview, "front": front, "lines": lines}
    written.append(write_json(fig_dir / "compare.json", result))
    written.append(write_manifest(fig_dir, figures, runs=[{"label": label, "path": str(run.path)}
                                                          for run, label in zip(runs, labels)]))
    return written, notes, lines, jsonable(result)
