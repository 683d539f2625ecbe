"""The cost of a step against the size of the run: `lcmsph_plot.py cost RUN_DIR...`.

From each run's summary.json: the wall time over the particle-steps (the sum over the steps of the
particles then in the run), in microseconds per particle-step, against the mean particles per step
(particle_steps / steps) on a log axis. Writes cost_per_particle_step.png and cost.json (one row per
run, with the phases of the step as fractions of their sum).
"""

from __future__ import annotations

import json
from pathlib import Path

from lcmsph_figures.run_data import RunData, RunDataError


def cost_row(run: RunData, label: str) -> dict:
    s = run.summary
    missing = [k for k in ("wall_s", "particle_steps", "steps", "particles_max") if k not in s]
    if missing:
        raise RunDataError(f"{run.path / 'summary.json'}: no {', '.join(missing)} (not a finished lcmsph run?)")
    if not s["particle_steps"] > 0 or not s["steps"] > 0:
        raise RunDataError(f"{run.path / 'summary.json'}: particle_steps {s['particle_steps']}, steps {s['steps']}: "
                           "the run took no step")
    phases = s.get("phase_wall_s") or {}
    total = sum(phases.values())
    return {
        "label": label,
        "solver": s.get("solver"),
        "linear_solver": s.get("linear_solver"),
        "spacing_m": s.get("spacing_m"),
        "particles_max": s["particles_max"],
        "mean_particles": s["particle_steps"] / s["steps"],
        "steps": s["steps"],
        "final_time_s": s.get("final_time_s"),
        "status": s.get("status"),
        "wall_s": s["wall_s"],
        "us_per_particle_step": 1e6 * s["wall_s"] / s["particle_steps"],
        "threads": s.get("threads"),
        "phase_fractions": {k: v / total for k, v in sorted(phases.items(), key=lambda kv: -kv[1])} if total > 0 else {},
    }


def plot_cost(runs: list[RunData], labels: list[str], out: Path, target_us: float | None = 1.0):
    import matplotlib.pyplot as plt

    rows = [cost_row(r, label) for r, label in zip(runs, labels)]
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    series: dict[str, list[dict]] = {}
    for row in rows:
        series.setdefault(row["label"].split(" ")[0], []).append(row)
    for name, group in series.items():
        group.sort(key=lambda r: r["mean_particles"])
        ax.plot([r["mean_particles"] for r in group], [r["us_per_particle_step"] for r in group], "o-", label=name)
        for r in group:
            ax.annotate(r["label"].split(" ", 1)[-1], (r["mean_particles"], r["us_per_particle_step"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_xscale("log")
    if target_us:
        ax.axhline(target_us, color="grey", ls="--", lw=1)
        ax.text(0.01, target_us, f"{target_us:g} µs", va="bottom", color="grey", fontsize=8,
                transform=ax.get_yaxis_transform())
    ax.set_xlabel("mean particles per step")
    ax.set_ylabel("wall time per particle-step, µs")
    ax.set_ylim(bottom=0.0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("cost of a step against the run's size")
    fig.subplots_adjust(left=0.1, right=0.95, bottom=0.12, top=0.92)
    png = out / "cost_per_particle_step.png"
    fig.savefig(png, dpi=120)
    plt.close(fig)
    table = out / "cost.json"
    table.write_text(json.dumps(rows, indent=2) + "\n")
    return [png, table], rows
