"""Case 3 (capillary pressure, paper section 6.3, Fig. 11): the shift of the time-averaged gate
pressure by p_c against the run without capillary pressure, and what the literal CSF force does."""
from __future__ import annotations

import math

import numpy as np

from lcmsph_figures.drawing import RUN_COLOURS, plt, save

from .markdown import SHOWN, Check, kpa, not_run, num, pct, verdict
from .resolution import particle_spacing_stats

REFERENCE = "case3_pc_off"
TESTED = ("case3_pc_0.1MPa", "case3_pc_1MPa", "case3_pc_10MPa")
AUTO = "case3_pc_auto"
CSF = "case3_csf_0.1MPa"
SWEEP = (REFERENCE, AUTO) + TESTED  # Fig. 11
WINDOW_START = 0.2  # s: the front is established
SHIFT_TOL = 0.05  # of |p_c|


def capillary_pressure(run) -> float | None:
    v = run.summary.get("capillary_pressure_Pa")
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def averaging_window(run, ref) -> tuple[float, float]:
    """From 0.2 s to the earlier first vent contact of the two runs, or to the end of the shorter
    run if that comes first."""
    ends = [float(np.nanmax(r.time)) for r in (run, ref)]
    ends += [t for t in (run.first_vent_contact_time(), ref.first_vent_contact_time()) if t is not None]
    return WINDOW_START, min(ends)


def mean_gate_pressure(run, t0, t1) -> float | None:
    """Time average (trapezoidal over the output rows) of the first gate's pressure on [t0, t1]."""
    p = run.gate_pressures()[0][1]
    t = run.time
    sel = (t >= t0) & (t <= t1) & np.isfinite(p)
    if sel.sum() < 2:
        return None
    tt, pp = t[sel], p[sel]
    return float(np.sum(0.5 * (pp[1:] + pp[:-1]) * np.diff(tt)) / (tt[-1] - tt[0]))


def gate_pressure_shift(run, ref) -> dict:
    """The mean gate pressure of `run` minus that of `ref` over the averaging window."""
    t0, t1 = averaging_window(run, ref)
    m, m_ref = mean_gate_pressure(run, t0, t1), mean_gate_pressure(ref, t0, t1)
    shift = m - m_ref if m is not None and m_ref is not None else None
    return {"window": (t0, t1), "mean_Pa": m, "ref_mean_Pa": m_ref, "shift_Pa": shift,
            "p_c_Pa": capillary_pressure(run)}


def front_depth(run):
    """Depth of the front's deepest point below the gate's edge, m, per output row."""
    y_gate = float(run.mold.gates[0].centre[1])
    return y_gate - run.series["front_ymin_m"]


def front_lead(run, ref) -> dict | None:
    """How far the front of `run` is ahead of that of `ref`: front depth below the gate and front
    width (front_xmax - front_xmin) from the time series, compared at the common output times."""
    t_end = min(float(np.nanmax(run.time)), float(np.nanmax(ref.time)))
    sel = (run.time <= t_end) & np.isfinite(run.series["front_ymin_m"])
    if sel.sum() < 2:
        return None
    t = run.time[sel]
    ok = np.isfinite(ref.series["front_ymin_m"])
    depth = front_depth(run)[sel] - np.interp(t, ref.time[ok], front_depth(ref)[ok])
    w_run = (run.series["front_xmax_m"] - run.series["front_xmin_m"])[sel]
    w_ref = np.interp(t, ref.time[ok], (ref.series["front_xmax_m"] - ref.series["front_xmin_m"])[ok])
    k = int(np.argmax(np.abs(depth)))
    return {"max_depth_lead_m": float(depth[k]), "at_t": float(t[k]),
            "last_t": float(t[-1]), "last_depth_lead_m": float(depth[-1]),
            "last_width_lead_m": float(w_run[-1] - w_ref[-1])}


def plot_shift(runs: dict, ref, path):
    """Top: (p_gate - p_gate of the reference) / |p_c| against time for each capillary run (the
    reference's pressure interpolated to the run's output times), with the averaging window.
    Bottom: how far that is from -1 (the shift by exactly p_c), on a log scale."""
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.5, 6.6), sharex=True, height_ratios=[3, 2],
                                 layout="constrained")
    t_ref, p_ref = ref.time, ref.gate_pressures()[0][1]
    windows = []
    styles = ["-", "--", ":", "-.", (0, (5, 1, 1, 1))]
    floor = 1e-16
    ax.axhline(-1.0, color="#bbbbbb", lw=4.0, zorder=1, label="shift = p_c")
    for k, (name, run) in enumerate(runs.items()):
        pc = capillary_pressure(run)
        if not pc:
            continue
        t, p = run.time, run.gate_pressures()[0][1]
        keep = t <= float(np.nanmax(t_ref))
        rel = (p[keep] - np.interp(t[keep], t_ref, p_ref)) / abs(pc)
        style = {"color": RUN_COLOURS[(k + 1) % len(RUN_COLOURS)], "ls": styles[k % len(styles)],
                 "lw": 2.2 - 0.35 * k}
        ax.plot(t[keep], rel, zorder=3, label=f"{name} (p_c = {kpa(pc)})", **style)
        bx.semilogy(t[keep], np.maximum(np.abs(rel + 1.0), floor), **style)
        windows.append(averaging_window(run, ref))
    ax.axhline(0.0, color="grey", lw=0.8)
    window = (max(w[0] for w in windows), min(w[1] for w in windows)) if windows else None
    if window:
        for a in (ax, bx):
            a.axvspan(*window, color="#dddddd", alpha=0.6, lw=0,
                      label="averaging window" if a is ax else None)
    ax.set_ylim(-1.6, 0.4)
    ax.set_xlim(0, float(np.nanmax(t_ref)))
    ax.set_ylabel(f"(p_gate - p_gate of {REFERENCE}) / |p_c|")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8.5, loc="upper right")
    ax.set_title("Capillary pressure: the gate pressure shift relative to |p_c| "
                 "(-1: lowered by exactly |p_c|)", fontsize=10)
    bx.set_ylim(floor / 2, 1.0)
    bx.set_xlabel("time (s)")
    bx.set_ylabel(f"|shift - p_c| / |p_c|\n(0 drawn at {floor:g})")
    bx.grid(alpha=0.3, which="major")
    return save(fig, path)


def spacing_history(run) -> tuple[np.ndarray, np.ndarray]:
    """(snapshot times, median nearest-neighbour distance of the resin particles over dx)."""
    times, medians = [], []
    for frame in run.snapshots():
        stats = particle_spacing_stats(run, frame.time) if np.isfinite(frame.time) else None
        if stats is not None:
            times.append(stats["t"])
            medians.append(stats["median"])
    return np.array(times), np.array(medians)


def plot_csf(csf, ref, path):
    """The literal CSF run against the reference: front depth below the gate, the maximum density
    variation, and how close the resin particles are to each other (clumping), over time."""
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(14.0, 4.3), layout="constrained")
    for k, (label, run) in enumerate(((REFERENCE, ref), (CSF, csf))):
        ax.plot(run.time, 100 * front_depth(run), color=RUN_COLOURS[k], lw=1.5, label=label)
        bx.semilogy(run.time, np.maximum(run.series["max_density_variation"], 1e-6),
                    color=RUN_COLOURS[k], lw=1.2, label=label)
        t, med = spacing_history(run)
        cx.plot(t, med, color=RUN_COLOURS[k], marker="o", ms=4, lw=1.2, label=label)
    ymax = 100 * (float(ref.mold.gates[0].centre[1]) - ref.mold.bbox()[2])
    ax.axhline(ymax, color="#1f4fd6", ls="--", lw=1.0, label="bottom vent")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("front depth below the gate (cm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    ax.set_title("Front depth (deepest resin particle)", fontsize=10)
    bx.set_xlabel("time (s)")
    bx.set_ylabel("max density variation |rho/rho0 - 1|")
    bx.grid(alpha=0.3, which="both")
    bx.legend(fontsize=9)
    bx.set_title("The maximum density variation", fontsize=10)
    cx.axhline(1.0, color="grey", lw=0.8, ls=":", label="square lattice")
    cx.set_ylim(0, 1.1)
    cx.set_xlabel("time (s)")
    cx.set_ylabel("median nearest-neighbour distance / dx")
    cx.grid(alpha=0.3)
    cx.legend(fontsize=9, loc="center right")
    cx.set_title("Clumping: how close the resin particles are", fontsize=10)
    status = csf.summary.get("status", "unfinished")
    fig.suptitle(f"The literal CSF force at p_c = -0.1 MPa (status: {status})", fontsize=11)
    return save(fig, path)


def capillary_checks(runs, all_runs) -> tuple[list[Check], dict]:
    """The Fig. 11 checks; all_runs maps names to StudyRun (for the unfinished CSF run)."""
    out, details = [], {}
    ref = runs.finished(REFERENCE)
    expected = f"shift = p_c within {100 * SHIFT_TOL:g} % of |p_c|"
    for name in TESTED:
        run = runs.finished(name)
        title = f"{name}: mean gate pressure minus {REFERENCE}'s"
        if run is None or ref is None:
            out.append(not_run(title, expected, runs.missing(name, REFERENCE)))
            continue
        s = gate_pressure_shift(run, ref)
        details[name] = s
        if s["shift_Pa"] is None or not s["p_c_Pa"]:
            out.append(Check(title, "no rows in the window or no p_c", expected, "FAIL"))
            continue
        err = (s["shift_Pa"] - s["p_c_Pa"]) / abs(s["p_c_Pa"])
        out.append(Check(title, f"{kpa(s['shift_Pa'])} vs p_c = {kpa(s['p_c_Pa'])} "
                                f"(error {num(100 * err, 2)} % of |p_c|; "
                                f"{s['window'][0]:.2g}-{s['window'][1]:.2g} s)",
                         expected, verdict(abs(err) <= SHIFT_TOL)))
    run = runs.finished(AUTO)
    title = f"{AUTO}: p_c from eqs. 3-4, shift and share of the gate pressure"
    if run is None or ref is None:
        out.append(not_run(title, "shown", runs.missing(AUTO, REFERENCE)))
    else:
        s = gate_pressure_shift(run, ref)
        details[AUTO] = s
        share = abs(s["p_c_Pa"]) / s["ref_mean_Pa"] if s["p_c_Pa"] and s["ref_mean_Pa"] else None
        out.append(Check(title, f"p_c = {num(s['p_c_Pa'])} Pa, shift {num(s['shift_Pa'])} Pa; "
                                f"|p_c| is {pct(share)} of the mean gate pressure "
                                f"({kpa(s['ref_mean_Pa'])})", "shown (< 1 % of the gate pressure)",
                         SHOWN))
    sr = all_runs.get(CSF)
    csf = sr.run if sr is not None and sr.run is not None and sr.run.summary else None  # ended
    title = f"{CSF}: the literal CSF force (resin in tension by |p_c|)"
    if csf is None or ref is None or not csf.gate_pressures():
        out.append(not_run(title, "shown", [n for n in (CSF, REFERENCE)
                                            if all_runs.get(n) is None or not all_runs[n].run
                                            or not all_runs[n].run.summary]))
    else:
        s = gate_pressure_shift(csf, ref)
        lead = front_lead(csf, ref)
        t_last = min(csf.final_time(), ref.final_time())
        nn, nn_ref = particle_spacing_stats(csf, t_last), particle_spacing_stats(ref, t_last)
        details[CSF] = {"shift": s, "lead": lead, "nn": nn, "nn_ref": nn_ref}
        mdv = csf.summary.get("max_density_variation")
        if mdv is None and "max_density_variation" in csf.series:
            mdv = float(np.nanmax(csf.series["max_density_variation"]))
        value = (f"shift {kpa(s['shift_Pa'])} (p_c {kpa(s['p_c_Pa'])}); "
                 + (f"front {100 * lead['max_depth_lead_m']:+.2f} cm deeper than the reference at "
                    f"t = {lead['at_t']:.2f} s, width {100 * lead['last_width_lead_m']:+.2f} cm at "
                    f"t = {lead['last_t']:.2f} s; " if lead else "")
                 + (f"median nearest-neighbour distance {nn['median']:.2f} dx at t = {nn['t']:.2f} s "
                    f"({nn_ref['median']:.2f} dx in the reference); " if nn and nn_ref else "")
                 + f"status {csf.summary.get('status', sr.state)}, max density variation {num(mdv)}")
        out.append(Check(title, value, "shown", SHOWN))
    return out, details
