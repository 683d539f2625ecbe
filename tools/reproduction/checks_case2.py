"""Case 2 (comb mold, paper section 6.2, Figs. 8-10): when each of the five branches fills and in
which order, with one gate and with three, and the centre/side gate pressure ratio."""
from __future__ import annotations

import math

import numpy as np

from lcmsph_figures.drawing import KPA, RUN_COLOURS, plt, save

from .markdown import SHOWN, Check, Reading, not_run, num, verdict

ONE, THREE = "case2_one_gate", "case2_three_gates"
BRANCH_FILLED = 0.95  # a branch is filled when 95 % of its nodes are wetted
BRANCH_HALF = 0.5  # shown as well: when half of its nodes are wetted (every branch gets there)
RATIO_FROM_FRACTION = 0.10  # the pressure ratio is averaged once 10 % of the mold is filled
# the reconstruction in docs/cases.md, used only if the run's vents do not mark the branch ends (m)
FALLBACK_BRANCHES = ((0.0, 0.01), (0.0175, 0.0275), (0.035, 0.045), (0.0525, 0.0625), (0.07, 0.08))
FALLBACK_BRANCH_TOP = 0.025


def branch_layout(run) -> tuple[list[tuple[float, float]], float]:
    """The branches' x ranges, left to right, and the height below which they are branches (m),
    from the run's mold: a branch ends at each vent on the bottom edge, and the branches reach up
    to the lowest outline corner above the bottom edge."""
    xmin, xmax, ymin, ymax = run.mold.bbox()
    tol = 1e-9 * max(xmax - xmin, ymax - ymin)
    bottom = [v for v in run.mold.vents
              if abs(v.start[1] - ymin) <= tol and abs(v.end[1] - ymin) <= tol]
    corners = [y for y in run.mold.outline[:, 1] if y > ymin + tol]
    if len(bottom) < 2 or not corners:
        return list(FALLBACK_BRANCHES), FALLBACK_BRANCH_TOP
    ranges = sorted((min(v.start[0], v.end[0]), max(v.start[0], v.end[0])) for v in bottom)
    return ranges, float(min(corners))


def branch_fill_times(run) -> list[dict]:
    """Per branch (numbered 1.. left to right): its node count, how many were wetted, and the
    times at which 95 % and 50 % of its fill_time.csv nodes are wetted (None: never)."""
    ranges, top = branch_layout(run)
    nodes = run.fill_time
    tol = 0.01 * run.spacing  # a node on a branch's side wall belongs to neither
    out = []
    # The row of nodes next to a branch's vent is left out: resin is removed as it crosses the vent
    # line, so a node less than a spacing above it never holds much more than half a cell of resin
    # and may never count as wetted, however full the branch is.
    vent_row = run.mold.bbox()[2] + run.spacing
    for k, (x0, x1) in enumerate(ranges, start=1):
        sel = (nodes.x > x0 + tol) & (nodes.x < x1 - tol) & (nodes.y < top - tol) & (nodes.y > vent_row)
        times = np.sort(np.where(np.isfinite(nodes.t[sel]), nodes.t[sel], np.inf))
        n = int(times.size)

        def time_to(fraction):
            t = float(times[max(0, math.ceil(fraction * n) - 1)]) if n else math.inf
            return t if math.isfinite(t) else None
        dry_y = nodes.y[sel][~np.isfinite(nodes.t[sel])]
        ymin = run.mold.bbox()[2]
        out.append({"branch": k, "x_m": (x0, x1), "nodes": n,
                    "wetted": int(np.isfinite(times).sum()),
                    "dry_within_m": float(dry_y.max() - ymin) if dry_y.size else None,
                    "fill_time_s": time_to(BRANCH_FILLED), "half_time_s": time_to(BRANCH_HALF)})
    return out


def fill_order(branches, key="fill_time_s") -> list[int]:
    """Branch numbers in the order they fill (never-filled ones last)."""
    return [b["branch"] for b in sorted(branches, key=lambda b: (b[key] is None, b[key] or 0.0))]


def whole_fill_time(run, branches) -> tuple[float | None, str]:
    """Time to 99 % filled (summary.json), else the last branch fill time."""
    t99 = run.time_to_fraction().get(0.99)
    if t99 is not None:
        return t99, "time to 99 %"
    times = [b["fill_time_s"] for b in branches]
    if None in times or not times:
        return None, "not filled"
    return max(times), "last branch filled"


def spread(branches, key="fill_time_s") -> float | None:
    times = [b[key] for b in branches]
    return None if None in times or not times else max(times) - min(times)


def pressure_ratio(run) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(time, p_centre / mean(p_left, p_right), rows in the averaging phase) for a run with gates
    'left', 'centre' and 'right'; None without them."""
    p = dict(run.gate_pressures())
    if not all(g in p for g in ("left", "centre", "right")):
        return None
    sides = 0.5 * (p["left"] + p["right"])
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(sides > 0, p["centre"] / sides, np.nan)
    phase = (run.filled_fraction >= RATIO_FROM_FRACTION) & np.isfinite(ratio)
    return run.time, ratio, phase


def mean_pressure_ratio(run) -> float | None:
    """Time average (trapezoidal) of the ratio over the rows after the first 10 % of the fill."""
    r = pressure_ratio(run)
    if r is None:
        return None
    t, ratio, phase = r
    if phase.sum() < 2:
        return None
    tt, rr = t[phase], ratio[phase]
    return float(np.sum(0.5 * (rr[1:] + rr[:-1]) * np.diff(tt)) / (tt[-1] - tt[0]))


def plot_pressure_ratio(run, label, path):
    t, ratio, phase = pressure_ratio(run)
    mean = mean_pressure_ratio(run)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.0, 6.2), sharex=True, height_ratios=[3, 2],
                                 layout="constrained")
    for k, (name, p) in enumerate(run.gate_pressures()):
        ax.plot(t, p * KPA, color=RUN_COLOURS[k], lw=1.4, label=f"gate {name}")
    ax.set_ylabel("gate pressure (kPa)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    ax.set_title(f"{label}: gate pressures and the centre/side ratio (Fig. 10)", fontsize=11)
    bx.plot(t, ratio, color="black", lw=1.2, label="p_centre / mean(p_left, p_right)")
    if phase.any():
        t0 = float(t[phase][0])
        bx.axvspan(t0, float(t[phase][-1]), color="#dddddd", alpha=0.6, lw=0,
                   label=f"averaged (from {100 * RATIO_FROM_FRACTION:g} % filled, t = {t0:.2f} s)")
    if mean is not None:
        bx.axhline(mean, color="#d62728", ls="--", lw=1.2, label=f"time average {mean:.3f}")
    bx.axhline(1.0, color="grey", lw=0.8)
    good = ratio[phase] if phase.any() else ratio[np.isfinite(ratio)]
    if good.size:
        lo, hi = float(np.percentile(good, 1)), float(np.percentile(good, 99))
        pad = 0.15 * max(hi - lo, 0.05)
        bx.set_ylim(min(lo, 1.0) - pad, max(hi, 1.0) + pad)
    bx.set_xlabel("time (s)")
    bx.set_ylabel("pressure ratio")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8.5, loc="best")
    bx.set_xlim(0, float(np.nanmax(t)))
    return save(fig, path)


def plot_branch_fill_times(results: dict, path):
    """Bars: each branch's fill time, one group per run."""
    fig, ax = plt.subplots(figsize=(7.0, 4.2), layout="constrained")
    names = list(results)
    width = 0.8 / max(1, len(names))
    for k, name in enumerate(names):
        branches = results[name]
        x = np.array([b["branch"] for b in branches]) + (k - 0.5 * (len(names) - 1)) * width
        t = [b["fill_time_s"] if b["fill_time_s"] is not None else 0.0 for b in branches]
        bars = ax.bar(x, t, width=width * 0.95, color=RUN_COLOURS[k],
                      label=f"{name}: {100 * BRANCH_FILLED:g} % wetted")
        half = [b["half_time_s"] if b["half_time_s"] is not None else np.nan for b in branches]
        ax.plot(x, half, ls="", marker="D", ms=5, color="black", zorder=4,
                label=f"{100 * BRANCH_HALF:g} % wetted" if k == 0 else None)
        for bar, b in zip(bars, branches):
            text = f"{b['fill_time_s']:.2f}" if b["fill_time_s"] is not None else "not\nfilled"
            ax.annotate(text, (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        ha="center", va="bottom", fontsize=7.5, xytext=(0, 2),
                        textcoords="offset points")
    ax.set_xticks(range(1, 6))
    ax.set_xticklabels([f"branch {k}" for k in range(1, 6)])
    ax.set_ylabel("time to that share of the branch's nodes wetted (s)")
    ax.margins(y=0.15)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=len(names) + 1,
              frameon=False)
    ax.set_title("Comb mold: branch fill times (branches numbered left to right)", fontsize=11)
    return save(fig, path)


def branch_results(runs) -> dict:
    out = {}
    for name in (ONE, THREE):
        run = runs.finished(name)
        if run is not None and run.fill_time is not None:
            out[name] = branch_fill_times(run)
    return out


def branch_checks(runs, branches: dict) -> list[Check]:
    out = []
    exp_order = "centre branch (3) first, outer ones (1, 5) last"
    if ONE in branches:
        order = fill_order(branches[ONE])
        ok = order[0] == 3 and set(order[-2:]) == {1, 5}
        never = [str(b["branch"]) for b in branches[ONE] if b["fill_time_s"] is None]
        out.append(Check(f"{ONE}: branch fill order", " -> ".join(map(str, order))
                         + (f" (not filled by the end of the run, so last: {', '.join(never)})"
                            if never else ""), exp_order, verdict(ok), Reading.BRANCH_ORDER))
    else:
        out.append(not_run(f"{ONE}: branch fill order", exp_order, [ONE]))
    if ONE in branches and THREE in branches:
        r1, r3 = runs.finished(ONE), runs.finished(THREE)
        t1, how1 = whole_fill_time(r1, branches[ONE])
        t3, how3 = whole_fill_time(r3, branches[THREE])
        ok = t1 is not None and t3 is not None and t3 < t1
        out.append(Check(f"{THREE}: whole fill vs one gate",
                         f"{num(t3)} s ({how3}) vs {num(t1)} s ({how1})", "shorter with three gates",
                         verdict(ok), Reading.BRANCH_SPREAD))
        s1, s3 = spread(branches[ONE]), spread(branches[THREE])
        if s1 is not None and s3 is not None:
            value = f"{num(s3)} s vs {num(s1)} s"
        else:
            value = "not comparable: " + "; ".join(
                f"{name}: branch {', '.join(str(b['branch']) for b in bs if b['fill_time_s'] is None)} "
                "never filled" for name, bs in ((THREE, branches[THREE]), (ONE, branches[ONE]))
                if any(b["fill_time_s"] is None for b in bs))
        out.append(Check(f"{THREE}: spread (max - min) of branch fill times vs one gate", value,
                         "smaller with three gates",
                         verdict(s1 is not None and s3 is not None and s3 < s1), Reading.BRANCH_SPREAD))
        h1, h3 = spread(branches[ONE], "half_time_s"), spread(branches[THREE], "half_time_s")
        out.append(Check(f"branches half wetted ({100 * BRANCH_HALF:g} % of the nodes): order and spread",
                         f"{ONE}: {' -> '.join(map(str, fill_order(branches[ONE], 'half_time_s')))}, "
                         f"spread {num(h1)} s; {THREE}: "
                         f"{' -> '.join(map(str, fill_order(branches[THREE], 'half_time_s')))}, "
                         f"spread {num(h3)} s", "shown (every branch gets there before the run ends)",
                         SHOWN))
    else:
        missing = runs.missing(ONE, THREE)
        out.append(not_run(f"{THREE}: whole fill vs one gate", "shorter with three gates", missing))
        out.append(not_run(f"{THREE}: spread of branch fill times vs one gate",
                           "smaller with three gates", missing))
    title = (f"{THREE}: p_centre / mean(p_left, p_right), time average from "
             f"{100 * RATIO_FROM_FRACTION:g} % filled")
    run = runs.finished(THREE)
    if run is None:
        out.append(not_run(title, "> 1 (paper: centre above sides)", [THREE]))
    else:
        mean = mean_pressure_ratio(run)
        out.append(Check(title, num(mean, 4) if mean is not None else "no left/centre/right gates",
                         "> 1 (paper: centre above sides)", verdict(mean is not None and mean > 1),
                         Reading.PRESSURE_RATIO))
    return out


def branch_table(branches: dict) -> tuple[list[str], list[list]]:
    count = max((len(bs) for bs in branches.values()), default=5)
    headers = ["run"] + [f"branch {k}" for k in range(1, count + 1)] + ["order", "spread"]
    rows = []
    for name, bs in branches.items():
        for key, label in (("fill_time_s", f"{100 * BRANCH_FILLED:g} %"),
                           ("half_time_s", f"{100 * BRANCH_HALF:g} %")):
            cells = [f"{b[key]:.2f} s" if b[key] is not None else
                     f"not filled ({b['wetted']}/{b['nodes']} nodes wet)" for b in bs]
            s = spread(bs, key)
            rows.append([f"{name}, {label} wetted"] + cells
                        + [" -> ".join(map(str, fill_order(bs, key))),
                           f"{s:.2f} s" if s is not None else "n/a"])
    return headers, rows
