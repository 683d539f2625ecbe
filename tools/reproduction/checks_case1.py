"""Case 1 (single gate, paper section 6.1, Figs. 4-7): the wetted fraction against U w t / A until
resin first reaches a vent, its linearity, the times to 90/95/99 % against the lower bound, the
shape of the gate pressure against a radial Darcy estimate, and the front shapes across the
three infusion velocities."""
from __future__ import annotations

import math

import numpy as np

from lcmsph_figures.compare import front_comparison
from lcmsph_figures.drawing import KPA, RUN_COLOURS, plt, save

from .markdown import SHOWN, Check, Reading, not_run, num, pct, verdict

CHECKED = ("case1_u005", "case1_u01")  # the full fills
VELOCITY_RUNS = ("case1_u005", "case1_u0005", "case1_u01")  # Fig. 7, the reference first
START_FRACTION = 0.05  # the linear window starts once the front is away from the gate
FRACTION_TOL = 0.005
R2_MIN = 0.9999
PHASE_START = 0.1  # the spreading phase runs from 0.1 t_vent to t_vent
CONCAVE_MIN = 0.8
# The sliding quadratic fits span +- 0.2 t_vent: the gate pressure carries particle noise of a few
# hundred Pa, which swamps the curvature of a logarithm late in the phase in narrower windows (the
# fraction at +- 0.1 t_vent is reported as well).
WINDOW_HALF = 0.2
NARROW_WINDOW_HALF = 0.1
# A gate of width w injecting at uniform velocity into a half plane: mirrored, a line source of
# length w; its mean pressure over the gate is that of a point source at r_0 = w exp(-3/2).
R0_UNIFORM_FLUX = math.exp(-1.5)


# ---- the wetted fraction (Fig. 5) ----------------------------------------------------------------

def spreading_rows(run):
    """Row indices of timeseries.csv with filled_fraction >= 5 % whose output interval ends before
    the first row in which resin has left through a vent (all such rows if it never has), and the
    index of that first vented row (None if never)."""
    f = run.filled_fraction
    vented = np.nan_to_num(run.series.get("vented_volume_m2", np.zeros_like(f)), nan=0.0)
    hit = np.nonzero(vented > 0)[0]
    i_vent = int(hit[0]) if hit.size else None
    end = i_vent if i_vent is not None else f.size
    rows = np.array([i for i in range(1, end) if f[i] >= START_FRACTION], dtype=int)
    return rows, i_vent


def front_extent_at(run, t) -> dict | None:
    """The front's width (front_xmax - front_xmin) and its depth below the gate (gate y -
    front_ymin) at the output row nearest t, m, with the half-disc area of that depth over the
    cavity area."""
    if "front_xmin_m" not in run.series:
        return None
    k = int(np.argmin(np.abs(run.time - t)))
    width = float(run.series["front_xmax_m"][k] - run.series["front_xmin_m"][k])
    depth = float(run.mold.gates[0].centre[1] - run.series["front_ymin_m"][k])
    return {"width_m": width, "depth_m": depth,
            "half_disc_fraction": 0.5 * math.pi * depth ** 2 / run.mold.cavity_area()}


def block_means(run):
    """filled_fraction_mean over blocks of consecutive output intervals at least one gate row
    period dx / U long (the gate converts a whole row of particles at once; a mean over a shorter
    interval still shows the steps): (block start, block end, mean), from the second row on."""
    t, fm = run.time, run.series["filled_fraction_mean"]
    dx, u = run.spacing, run.mold.gates[0].velocity
    period = dx / u if u else 0.0
    interval = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    n = max(1, math.ceil(period / interval - 0.01))  # output intervals per block
    starts, ends, means = [], [], []
    for k in range(0, t.size - 1, n):
        j = min(k + n, t.size - 1)
        dt = np.diff(t[k:j + 1])
        starts.append(t[k])
        ends.append(t[j])
        means.append(float(np.sum(fm[k + 1:j + 1] * dt) / np.sum(dt)))
    return np.array(starts), np.array(ends), np.array(means)


def interval_mid_times(run, rows):
    t = run.time
    return 0.5 * (t[rows - 1] + t[rows])


def wetted_fraction_deviation(run) -> dict:
    """Max |relative deviation| of filled_fraction_mean (the mean over each output interval) from
    the mean of U w t / A over the same interval, over the spreading rows."""
    rows, i_vent = spreading_rows(run)
    t_lb = run.fill_time_lower_bound()
    out = {"rows": int(rows.size), "t_vent": None, "f_vent": None, "max_rel": None}
    if i_vent is not None:
        out["t_vent"] = float(run.time[i_vent])
        out["f_vent"] = float(run.filled_fraction[i_vent])
    if rows.size == 0 or not t_lb:
        return out
    expected = interval_mid_times(run, rows) / t_lb
    dev = run.series["filled_fraction_mean"][rows] / expected - 1.0
    k = int(np.argmax(np.abs(dev)))
    out.update(max_rel=float(abs(dev[k])), at_t=float(run.time[rows[k]]))
    return out


def wetted_fraction_fit(run) -> dict | None:
    """Least-squares line of filled_fraction_mean against the interval mid-times over the spreading
    rows: the slope relative to 1 / fill_time_lower_bound, the intercept and R^2."""
    rows, _ = spreading_rows(run)
    t_lb = run.fill_time_lower_bound()
    if rows.size < 3 or not t_lb:
        return None
    t = interval_mid_times(run, rows)
    f = run.series["filled_fraction_mean"][rows]
    slope, intercept = np.polyfit(t, f, 1)
    resid = f - (slope * t + intercept)
    r2 = 1.0 - float(np.sum(resid ** 2)) / float(np.sum((f - f.mean()) ** 2))
    return {"slope_rel": float(slope * t_lb - 1.0), "intercept": float(intercept), "r2": r2,
            "rows": int(rows.size)}


def fill_time_ratios(run) -> dict:
    """{fraction: (time to that fraction, lower bound f A/(U w), ratio)} for 90, 95, 99 %; the
    time is None where the run did not get there."""
    t_lb = run.fill_time_lower_bound()
    reached = run.time_to_fraction()
    out = {}
    for f in (0.9, 0.95, 0.99):
        t = reached.get(f)
        bound = f * t_lb if t_lb else None
        out[f] = (t, bound, t / bound if t is not None and bound else None)
    return out


# ---- the gate pressure (Fig. 6) ------------------------------------------------------------------

def gate_series(run):
    """(time, pressure) of the run's first gate, finite rows only."""
    name, p = run.gate_pressures()[0]
    ok = np.isfinite(run.time) & np.isfinite(p)
    return run.time[ok], p[ok]


def local_quadratic(t, p, centre, half_width, lo, hi):
    """Least-squares quadratic of p(t) over [centre - half_width, centre + half_width] clipped to
    [lo, hi]: (value, slope, second derivative) at `centre`, or None with fewer than 5 rows."""
    sel = (t >= max(lo, centre - half_width)) & (t <= min(hi, centre + half_width))
    if sel.sum() < 5:
        return None
    c2, c1, c0 = np.polyfit(t[sel] - centre, p[sel], 2)
    return float(c0), float(c1), float(2.0 * c2)


def gate_pressure_concavity(run, t_vent) -> dict | None:
    """Over the spreading phase, the output rows from 0.1 t_vent up to (not including) the first
    row in which resin has left through a vent (t_vent; that row's gate pressure already feels the
    vent): the fraction of rows at which a sliding least-squares quadratic (+- WINDOW_HALF t_vent,
    clipped to the phase) of the gate pressure curves downwards, and the RMS residuals of fits
    p = a + b ln t and p = a + b exp(t / tau) (tau > 0, the best of a scan) over the phase."""
    t, p = gate_series(run)
    lo = PHASE_START * t_vent
    phase = (t >= lo) & (t < t_vent - 1e-9)
    if phase.sum() < 10:
        return None
    hi = float(t[phase].max())

    k_vent = int(np.argmin(np.abs(t - t_vent)))
    jump = (float(p[k_vent] - 0.5 * (p[k_vent - 1] + p[k_vent + 1]))
            if 0 < k_vent < t.size - 1 else None)

    def concave_fraction(half):
        fits = [local_quadratic(t, p, c, half * t_vent, lo, hi) for c in t[phase]]
        curv = np.array([q[2] for q in fits if q is not None])
        return float(np.mean(curv < 0)) if curv.size else math.nan, int(curv.size)
    fraction, windows = concave_fraction(WINDOW_HALF)
    narrow, _ = concave_fraction(NARROW_WINDOW_HALF)
    tp, pp = t[phase], p[phase]
    log_rms = _linear_fit_rms(np.log(tp), pp)
    exp_rms, exp_tau = math.inf, None
    for tau in t_vent * np.logspace(-1.5, 2.0, 200):
        r = _linear_fit_rms(np.exp((tp - hi) / tau), pp)
        if r < exp_rms:
            exp_rms, exp_tau = r, float(tau)
    return {"concave_fraction": fraction, "windows": windows, "concave_fraction_narrow": narrow,
            "vent_row_jump_Pa": jump,
            "log_rms_Pa": log_rms, "exp_rms_Pa": exp_rms, "exp_tau_s": exp_tau,
            "phase": (lo, hi)}


def _linear_fit_rms(x, y) -> float:
    a = np.column_stack([np.ones_like(x), x])
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    return float(np.sqrt(np.mean((y - a @ coef) ** 2)))


def darcy_parameters(run) -> dict:
    """The numbers of the radial Darcy estimate: the bulk preform's, the resin's, the first gate's."""
    g, gate = run.geometry, run.mold.gates[0]
    return {"eps": g.preform.porosity, "mu": g.resin.viscosity, "K": g.preform.permeability,
            "U": float(gate.velocity), "w": gate.length}


def radial_darcy_pressure(run, t, r0_over_w: float = 0.5):
    """The half-plane radial Darcy estimate of the gate pressure at constant rate:
    p = eps U w mu / (pi K) ln(r_f / r_0), r_f = sqrt(2 U w t / pi) (a half disc of area U w t),
    r_0 = w / 2; nan where r_f < r_0."""
    d = darcy_parameters(run)
    t = np.asarray(t, dtype=float)
    r_f = np.sqrt(2.0 * d["U"] * d["w"] * np.maximum(t, 0.0) / math.pi)
    r_0 = r0_over_w * d["w"]
    amp = d["eps"] * d["U"] * d["w"] * d["mu"] / (math.pi * d["K"])
    with np.errstate(divide="ignore"):
        p = amp * np.log(r_f / r_0)
    return np.where(r_f >= r_0, p, np.nan)


def front_radius(run, t):
    d = darcy_parameters(run)
    return math.sqrt(2.0 * d["U"] * d["w"] * t / math.pi)


def pressure_ratio_to_estimate(run, t_vent) -> dict:
    """Simulated (local quadratic over +- 0.1 t_vent) over estimated gate pressure at t_vent / 2 and
    t_vent, for r_0 = w/2 and for the uniform-flux gate's r_0 = w exp(-3/2)."""
    t, p = gate_series(run)
    out = {}
    for label, tc in (("half", 0.5 * t_vent), ("vent", t_vent)):
        q = local_quadratic(t, p, tc, NARROW_WINDOW_HALF * t_vent, 0.0, math.inf)
        est = float(radial_darcy_pressure(run, [tc])[0])
        est_u = float(radial_darcy_pressure(run, [tc], R0_UNIFORM_FLUX)[0])
        out[label] = {"t": tc, "sim_Pa": q[0] if q else None, "est_Pa": est, "est_uniform_Pa": est_u,
                      "ratio": q[0] / est if q and math.isfinite(est) and est > 0 else None,
                      "ratio_uniform": q[0] / est_u if q and est_u > 0 else None,
                      "r_f_over_w": front_radius(run, tc) / darcy_parameters(run)["w"]}
    return out


def plot_gate_pressure_theory(runs, labels, path):
    """One panel per run: the gate pressure, the radial Darcy estimate (dotted while r_f < w,
    where it does not apply), and the first vent contact."""
    fig, axes = plt.subplots(1, len(runs), figsize=(4.6 * len(runs) + 0.6, 4.3), squeeze=False,
                             layout="constrained")
    for ax, run, label in zip(axes[0], runs, labels):
        t, p = gate_series(run)
        t_vent = run.first_vent_contact_time()
        t_end = float(t.max())
        ax.plot(t, p * KPA, color=RUN_COLOURS[0], lw=1.0, label="SPH gate pressure")
        tt = np.linspace(0.0, t_end, 400)
        w = darcy_parameters(run)["w"]
        valid = np.array([front_radius(run, x) >= w for x in tt])
        for r0, colour, ls, text in ((0.5, "black", "--", "r_0 = w/2"),
                                     (R0_UNIFORM_FLUX, "#2ca02c", "-.", "r_0 = w exp(-3/2)")):
            est = radial_darcy_pressure(run, tt, r0)
            ax.plot(tt[~valid], est[~valid] * KPA, color=colour, ls=":", lw=1.4)
            ax.plot(tt[valid], est[valid] * KPA, color=colour, ls=ls, lw=1.4,
                    label=f"radial Darcy, {text}")
        if t_vent is not None:
            ax.axvline(t_vent, color="#1f4fd6", ls="--", lw=1.0,
                       label=f"first vent contact ({t_vent:.2f} s)")
            ax.axvspan(PHASE_START * t_vent, t_vent, color="#dddddd", alpha=0.5, lw=0,
                       label="spreading phase (concavity check)")
        ax.set_xlim(0, t_end)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("gate pressure (kPa)")
        ax.grid(alpha=0.3)
        ax.set_title(label, fontsize=10)
        ax.legend(fontsize=7.5, loc="lower right")
    fig.suptitle("Gate pressure and the half-plane radial Darcy estimate "
                 "p = (eps U w mu / pi K) ln(r_f / r_0), r_f = (2 U w t / pi)^1/2\n"
                 "(dotted while r_f < w, outside its range; r_0 = w exp(-3/2): the mean over a "
                 "uniform-flux gate)", fontsize=10)
    return save(fig, path)


def plot_wetted_fraction_scaled(runs, labels, path):
    """Top: filled_fraction_mean (over blocks of at least one gate row period) against the block's
    mid-time in units of A / (U w), all velocities on one line, with each run's first vent contact.
    Bottom: its relative deviation from U w t / A until the first vent contact, with the check's
    band."""
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.0, 6.8), height_ratios=[3, 2], sharex=True,
                                 layout="constrained")
    top = 0.0
    for k, (run, label) in enumerate(zip(runs, labels)):
        t_lb = run.fill_time_lower_bound()
        t0, t1, fm = block_means(run)
        tm = 0.5 * (t0 + t1)
        style = {"color": RUN_COLOURS[k], "ls": ("-", "--", ":", "-.")[k % 4]}
        ax.plot(tm / t_lb, 100 * fm, lw=1.8, label=label, **style)
        tv = run.first_vent_contact_time()
        before = t1 < (tv if tv is not None else math.inf) - 1e-9
        bx.plot(tm[before] / t_lb, 100 * (fm[before] / (tm[before] / t_lb) - 1), lw=1.5, **style)
        top = max(top, float(tm.max() / t_lb))
        if tv is not None:
            ax.plot([tv / t_lb], [100 * float(np.interp(tv, tm, fm))], marker="o", ms=7, mfc="none",
                    color=RUN_COLOURS[k])
    x = np.linspace(0, min(top, 1.0), 50)
    ax.plot(x, 100 * x, color="black", ls="--", lw=1.0, label="U w t / A (no venting loss)")
    ax.plot([], [], ls="", marker="o", mfc="none", color="grey", label="first vent contact")
    ax.set_xlim(0, top)
    ax.set_ylim(0, 105)
    ax.set_ylabel("filled fraction, mean over\neach output interval (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9, loc="lower right")
    ax.set_title("Case 1: wetted fraction against U w t / A (Fig. 5)")
    bx.axhspan(-100 * FRACTION_TOL, 100 * FRACTION_TOL, color="#dddddd", alpha=0.6, lw=0,
               label=f"check band +- {100 * FRACTION_TOL:g} % (from 5 % filled)")
    bx.axhline(0, color="black", lw=0.8)
    bx.set_ylim(-3 * 100 * FRACTION_TOL, 3 * 100 * FRACTION_TOL)
    bx.set_xlabel("t U w / A  (time over the fill time without venting loss)")
    bx.set_ylabel("deviation from U w t / A (%)\nuntil first vent contact")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=9, loc="lower right")
    return save(fig, path)


# ---- the checks ------------------------------------------------------------------------------------

def wetted_fraction_checks(runs) -> list[Check]:
    out = []
    for name in CHECKED:
        run = runs.finished(name)
        exp_dev = f"<= {100 * FRACTION_TOL:g} %"
        title = f"{name}: wetted fraction vs U w t / A, 5 % filled to first vent contact"
        if run is None:
            out += [not_run(title, exp_dev, [name]),
                    not_run(f"{name}: linearity (Fig. 5)", "slope within 0.5 %, R^2 >= 0.9999", [name]),
                    not_run(f"{name}: times to 90/95/99 % fill", "t_f >= f A/(U w)", [name])]
            continue
        dev = wetted_fraction_deviation(run)
        vent = (f"; first vent contact at t = {dev['t_vent']:.3g} s, {pct(dev['f_vent'], 1)} filled"
                if dev["t_vent"] is not None else "; no vent contact")
        if dev["max_rel"] is None:
            out.append(Check(title, "no rows in the window" + vent, exp_dev, "FAIL"))
        else:
            out.append(Check(title, f"max {pct(dev['max_rel'], 3)} over {dev['rows']} intervals" + vent,
                             exp_dev, verdict(dev["max_rel"] <= FRACTION_TOL)))
        fit = wetted_fraction_fit(run)
        if fit is None:
            out.append(Check(f"{name}: linearity (Fig. 5)", "too few rows", "", "FAIL"))
        else:
            out.append(Check(f"{name}: linearity (Fig. 5), least-squares line",
                             f"slope {100 * fit['slope_rel']:+.3f} % vs U w / A, R^2 = {fit['r2']:.6f}",
                             f"slope within {100 * FRACTION_TOL:g} %, R^2 >= {R2_MIN}",
                             verdict(abs(fit["slope_rel"]) <= FRACTION_TOL and fit["r2"] >= R2_MIN)))
        ratios = fill_time_ratios(run)
        parts, ok = [], True
        for f, (t, bound, ratio) in ratios.items():
            if t is None:
                parts.append(f"{100 * f:g} %: not reached")
                ok = False
            else:
                parts.append(f"{100 * f:g} %: {t:.3g} s = {ratio:.3f} x")
                ok &= t >= bound
        out.append(Check(f"{name}: times to 90/95/99 % fill vs lower bound f A/(U w)",
                         "; ".join(parts), "t_f >= f A/(U w) (ratio >= 1)", verdict(ok)))
    return out


def gate_pressure_checks(runs) -> tuple[list[Check], dict]:
    out, details = [], {}
    for name in CHECKED:
        run = runs.finished(name)
        expected = f"concave on >= {100 * CONCAVE_MIN:g} % of the phase"
        title = f"{name}: gate pressure shape, {PHASE_START:g} t_vent to the last row before t_vent (Fig. 6)"
        if run is None:
            out += [not_run(title, expected, [name]),
                    not_run(f"{name}: gate pressure / radial Darcy estimate", "shown", [name])]
            continue
        t_vent = run.first_vent_contact_time()
        if t_vent is None or not run.gate_pressures():
            out.append(Check(title, "no vent contact or no gate pressure", expected, "FAIL"))
            continue
        conc = gate_pressure_concavity(run, t_vent)
        ratio = pressure_ratio_to_estimate(run, t_vent)
        dp = darcy_parameters(run)
        details[name] = {"concavity": conc, "ratio": ratio, "t_vent": t_vent,
                         "ln2_Pa": dp["eps"] * dp["U"] * dp["w"] * dp["mu"] / (math.pi * dp["K"])
                         * math.log(2.0)}
        if conc is None:
            out.append(Check(title, "too few rows in the phase", expected, "FAIL"))
        else:
            out.append(Check(title, f"concave on {pct(conc['concave_fraction'], 0)} of "
                                    f"{conc['windows']} windows; RMS residual of a + b ln t "
                                    f"{num(conc['log_rms_Pa'] * KPA)} kPa, of a + b exp(t/tau) "
                                    f"{num(conc['exp_rms_Pa'] * KPA)} kPa",
                             expected + " (Darcy: logarithm-like)",
                             verdict(conc["concave_fraction"] >= CONCAVE_MIN)))
        h, v = ratio["half"], ratio["vent"]
        out.append(Check(f"{name}: gate pressure / radial Darcy estimate",
                         f"r_0 = w/2: {num(h['ratio'])} at t_vent/2 ({num(h['sim_Pa'] * KPA)} vs "
                         f"{num(h['est_Pa'] * KPA)} kPa), {num(v['ratio'])} at t_vent "
                         f"({num(v['sim_Pa'] * KPA)} vs {num(v['est_Pa'] * KPA)} kPa); "
                         f"r_0 = w exp(-3/2) (uniform-flux gate): {num(h['ratio_uniform'])} and "
                         f"{num(v['ratio_uniform'])}", "shown", SHOWN))
    return out, details


def max_difference_location(ref_profile, profile, depth) -> dict:
    """Where along the gate two front profiles differ most (u, and the reference's depth there),
    and the largest difference where the reference front is deeper than half the comparison depth
    (away from the flanks, where the front runs nearly along the gate's normal)."""
    ref, other = np.asarray(ref_profile["depth_m"], float), np.asarray(profile["depth_m"], float)
    diff = np.where(np.isfinite(ref) & np.isfinite(other), np.abs(other - ref), -1.0)
    k = int(np.argmax(diff))
    core = diff[np.nan_to_num(ref, nan=0.0) >= 0.5 * depth]
    return {"u_m": float(np.asarray(ref_profile["u_m"])[k]), "depth_m": float(ref[k]),
            "core_max_m": float(core.max()) if core.size and core.max() >= 0 else None}


def front_shape_checks(runs, spacing_tol: float = 2.0) -> tuple[list[Check], dict | None]:
    """Fig. 7: front shapes at a common depth against case1_u005, within 2 particle spacings."""
    ref_name = VELOCITY_RUNS[0]
    present = [n for n in VELOCITY_RUNS if runs.finished(n) is not None]
    out = []
    if ref_name not in present or len(present) < 2:
        for n in VELOCITY_RUNS[1:]:
            out.append(not_run(f"{n}: front shape vs {ref_name} (Fig. 7)",
                               f"max <= {spacing_tol:g} spacings", runs.missing(ref_name, n)))
        out.append(not_run("front width along the gate (Fig. 7)", "shown",
                           runs.missing(*VELOCITY_RUNS)))
        return out, None
    fronts = [runs.finished(n) for n in present]
    notes: list[str] = []
    result = front_comparison(fronts, present, None, notes)
    dx = fronts[0].spacing
    tol_mm = spacing_tol * dx * 1e3
    widths = []
    for entry in result["runs"]:
        w = entry["front_width_m"]
        widths.append(f"{entry['label']} {w * 100:.2f} cm" if w is not None else
                      f"{entry['label']} {entry['status']}")
        if entry["label"] == ref_name:
            continue
        title = (f"{entry['label']}: front shape vs {ref_name} at depth "
                 f"{result['depth_m'] * 100:.2f} cm (Fig. 7)")
        diff = entry["front_difference_mm"]
        if not diff or diff["max"] is None:
            out.append(Check(title, f"no common front ({entry['status']})", f"max <= {tol_mm:g} mm", "FAIL"))
        else:
            where = max_difference_location(result["runs"][0]["profile"], entry["profile"],
                                            result["depth_m"])
            entry["max_location"] = where
            core = (f"; {1e3 * where['core_max_m']:.2f} mm where the front is deeper than half "
                    "the comparison depth"
                    if where["core_max_m"] is not None else "")
            out.append(Check(title, f"max {diff['max']:.2f} mm (at {100 * where['u_m']:+.2f} cm along "
                                    f"the gate, where the reference front is {100 * where['depth_m']:.2f} "
                                    f"cm deep), RMS {diff['rms']:.2f} mm" + core,
                             f"max <= {tol_mm:g} mm ({spacing_tol:g} spacings)",
                             verdict(diff["max"] <= tol_mm), Reading.FRONT_FLANK))
    for n in VELOCITY_RUNS:
        if n not in present:
            out.append(not_run(f"{n}: front shape vs {ref_name} (Fig. 7)", f"max <= {tol_mm:g} mm", [n]))
    out.append(Check("front width along the gate at that depth (Fig. 7)", "; ".join(widths),
                     "paper: the faster one slightly narrower", SHOWN))
    result["notes"] = notes
    return out, result
