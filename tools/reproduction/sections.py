"""The figure sections of REPORT.md: case 1, case 2, case 3 and the resolution study. Each
function returns markdown lines; numbers come from the checks' details, figures from
figures_all.Figures (a missing one is said to be not run)."""
from __future__ import annotations

from . import checks_case1 as c1
from . import checks_case2 as c2
from . import checks_case3 as c3
from . import resolution as res
from .markdown import cases_link, image, kpa, link, num, pct, table
from .study_runs import how_to_run


class Context:
    def __init__(self, runs, all_runs, figs, out_dir, details):
        self.runs, self.all_runs, self.figs, self.out_dir, self.details = \
            runs, all_runs, figs, out_dir, details

    def fig(self, group, name, alt, width=None, missing=None):
        path = self.figs.get(group, name)
        if path is None:
            needs = missing if missing is not None else [group.replace("compare_", "")]
            return f"*({alt}: not run; {how_to_run(needs)})*"
        return image(path, self.out_dir, alt, width)

    def links(self, names, figure, text):
        parts = [link(self.figs.get(n, figure), self.out_dir, n) for n in names
                 if self.figs.get(n, figure) is not None]
        return f"{text}: " + ", ".join(parts) + "." if parts else ""


def case1_section(ctx: Context) -> list[str]:
    runs, d = ctx.runs, ctx.details
    out = ["## Case 1: single gate (paper section 6.1, Figs. 4-7)", "",
           "Mold 8 x 3 cm, a 2 cm gate centred on the top edge, vents on the left, right and bottom "
           "edges; infusion at 0.005, 0.05 and 0.1 m/s.", ""]
    out += ["### Resin distribution (Fig. 4b)", "",
            ctx.fig("case1_u005", "snapshots.png", "case1_u005 snapshots", missing=["case1_u005"]), "",
            ctx.links(("case1_u01", "case1_u0005"), "snapshots.png", "The other velocities"), ""]
    out += ["### Wetted fraction (Fig. 5)", "",
            ctx.fig("compare_case1", "wetted_fraction_scaled.png", "wetted fraction against U w t / A",
                    missing=list(c1.VELOCITY_RUNS)), ""]
    for name in c1.CHECKED:
        run = runs.finished(name)
        if run is None:
            continue
        dev, fit = c1.wetted_fraction_deviation(run), c1.wetted_fraction_fit(run)
        if dev["max_rel"] is None or fit is None:
            continue
        vent = (f"Resin first leaves through a vent at t = {dev['t_vent']:.3g} s with "
                f"{pct(dev['f_vent'], 1)} of the mold filled"
                if dev["t_vent"] is not None else "No resin reaches a vent")
        ext = c1.front_extent_at(run, dev["t_vent"]) if dev["t_vent"] is not None else None
        if ext:
            vent += (f" (the front is then {100 * ext['width_m']:.2f} cm wide and "
                     f"{100 * ext['depth_m']:.2f} cm deep; a half disc that deep would fill "
                     f"{pct(ext['half_disc_fraction'], 0)})")
        out.append(f"- **{name}**: {vent}. Until then the interval-mean filled fraction stays "
                   f"within {pct(dev['max_rel'], 3)} of U w t / A ({dev['rows']} intervals from "
                   f"5 % filled); the least-squares slope is {100 * fit['slope_rel']:+.3f} % off U w / A "
                   f"with R^2 = {fit['r2']:.6f}. " + _fill_times_text(run))
    out += ["", f"{cases_link(ctx.out_dir, 'Case 1: single gate')} expects the first vent contact at "
            "about 58 % filled, 1.4 s at 0.05 m/s. "
            "After it the filled fraction falls below the line: resin leaves through the vents while "
            "the last air lingers in the corners where two vents meet. "
            + ctx.links(c1.VELOCITY_RUNS, "wetted_fraction.png", "Per-run figures"), ""]
    out += ["### Gate pressure (Fig. 6)", "",
            ctx.fig("compare_case1", "gate_pressure_theory.png",
                    "gate pressure and the radial Darcy estimate",
                    missing=list(c1.VELOCITY_RUNS)), ""]
    out += _gate_pressure_text(d.get("gate_pressure", {}))
    out += ["### Fill-time maps", "",
            " ".join(x for x in (ctx.fig("case1_u005", "fill_time_map.png", "case1_u005 fill time", "49%",
                                         ["case1_u005"]),
                                 ctx.fig("case1_u01", "fill_time_map.png", "case1_u01 fill time", "49%",
                                         ["case1_u01"]))), "",
            ctx.links(("case1_u0005",), "fill_time_map.png", "0.005 m/s (to 10 s)"), ""]
    out += ["### Front shapes across the velocities (Fig. 7)", "",
            ctx.fig("compare_case1", "front_shapes_compare.png", "front shapes",
                    missing=list(c1.VELOCITY_RUNS)), ""]
    front = d.get("front")
    if front:
        out.append(f"Fronts compared when their centre is {100 * front['depth_m']:.2f} cm below the "
                   f"gate ({front['depth_source']}), on the fill-time maps:")
        out.append("")
        rows = []
        for e in front["runs"]:
            diff = e["front_difference_mm"] or {}
            rows.append([e["label"], num(e["t_star_s"]) + " s" if e["t_star_s"] else e["status"],
                         f"{100 * e['front_width_m']:.2f} cm" if e["front_width_m"] else "n/a",
                         f"{diff['max']:.2f} / {diff['rms']:.2f}" if diff.get("max") is not None else
                         ("reference" if e["label"] == front["reference"] else "n/a")])
        out += [table(["run", "time t* at that depth", "front width along the gate",
                       "shape difference vs reference, max / RMS (mm)"], rows), ""]
        for n in front.get("notes", []):
            out.append(f"- note: {n}")
        widths = [e["front_width_m"] for e in front["runs"] if e["front_width_m"]]
        dx = runs.finished(c1.VELOCITY_RUNS[0]).spacing
        if len(widths) > 1:
            spread_w = max(widths) - min(widths)
            out.append(f"The paper finds the faster front slightly narrower. Here the widths differ by at "
                       f"most {1e3 * spread_w:.1f} mm"
                       + (", less than a particle spacing: no difference this resolution can show."
                          if spread_w < dx else "."))
        out.append("")
    return out


def _fill_times_text(run) -> str:
    parts = []
    for f, (t, bound, ratio) in c1.fill_time_ratios(run).items():
        parts.append(f"{100 * f:g} % at {t:.3g} s ({ratio:.2f} x f A/(U w))" if t is not None
                     else f"{100 * f:g} % not reached")
    return "Filled " + ", ".join(parts) + "."


def _gate_pressure_text(details: dict) -> list[str]:
    out = []
    for name, g in details.items():
        conc, r = g["concavity"], g["ratio"]
        if conc is None:
            continue
        out.append(f"- **{name}** (first vent contact {g['t_vent']:.3g} s): a sliding quadratic "
                   f"(+- {c1.WINDOW_HALF:g} t_vent) curves downwards on {pct(conc['concave_fraction'], 0)} "
                   f"of the phase {conc['phase'][0]:.3g}-{conc['phase'][1]:.3g} s "
                   f"({pct(conc['concave_fraction_narrow'], 0)} with +- {c1.NARROW_WINDOW_HALF:g} t_vent, "
                   f"where the particle noise of the gate pressure starts to show); a + b ln t fits "
                   f"with an RMS residual of {kpa(conc['log_rms_Pa'])}, the best a + b exp(t/tau) with "
                   f"{kpa(conc['exp_rms_Pa'])} (tau = {num(conc['exp_tau_s'])} s"
                   + (", i.e. a straight line" if conc["exp_tau_s"] and conc["exp_tau_s"] > 20 * g["t_vent"]
                      else "") + "). "
                   + (f"The output row at t_vent is left out: its gate pressure stands "
                      f"{kpa(conc['vent_row_jump_Pa'])} above the mean of its neighbours, as resin first "
                      "reaches the vent. " if conc.get("vent_row_jump_Pa") is not None else "")
                   + f"Simulated over estimated: {num(r['half']['ratio'])} (r_0 = w/2) and "
                   f"{num(r['half']['ratio_uniform'])} (r_0 = w e^-3/2) at t_vent/2 "
                   f"(r_f = {r['half']['r_f_over_w']:.2f} w), {num(r['vent']['ratio'])} and "
                   f"{num(r['vent']['ratio_uniform'])} at t_vent (r_f = {r['vent']['r_f_over_w']:.2f} w).")
    if out:
        out += ["", "The paper calls the rise \"nearly exponential\". Darcy flow from a gate into a "
                "spreading half disc at constant rate gives p = (eps U w mu / pi K) ln(r_f / r_0) with "
                "r_f growing as t^1/2: a logarithm in t, concave, which is what the simulation shows. The "
                "estimate with r_0 = w/2 (the gate's half width) sits well below the simulation: that "
                "radius is too large for the near field of a gate of uniform inflow. Mirrored in the "
                "wall, such a gate is a uniform line source of length w, whose mean pressure over the "
                "gate is that of a point source at r_0 = w exp(-3/2) = 0.22 w, which brings the "
                "estimate to within a few per cent of the simulation, even at r_f of about w, where "
                "the far-field form is not yet strictly valid. (Changing r_0 by a factor 2 moves the "
                "estimate by (eps U w mu / pi K) ln 2"
                + "".join(f", {kpa(g['ln2_Pa'])} for {name}" for name, g in details.items()
                          if g.get("ln2_Pa")) + ".)", ""]
    return out


def case2_section(ctx: Context) -> list[str]:
    runs = ctx.runs
    one, three = c2.ONE, c2.THREE
    dx = [runs.finished(n).spacing for n in (one, three) if runs.finished(n) is not None]
    out = ["## Case 2: comb mold, one gate and three (paper section 6.2, Figs. 8-10)", "",
           "The paper gives no dimensions for the parts; this is the reconstruction in "
           f"{cases_link(ctx.out_dir, 'Case 2: the comb mold')}: a body "
           "8 x 3.5 cm over five branches 1 cm wide and 2.5 cm long, three round cavities of radius "
           "0.6 cm, 1 cm gates at 0.05 m/s on the top edge, a vent at the end of each branch"
           + (f", run at dx = {1e3 * dx[0]:g} mm" if dx else "") + ".", ""]
    out += ["### Resin distribution (Fig. 9)", "",
            " ".join((ctx.fig(one, "snapshots.png", f"{one} snapshots", "49%", [one]),
                      ctx.fig(three, "snapshots.png", f"{three} snapshots", "49%", [three]))), ""]
    out += ["### Fill-time maps", "",
            " ".join((ctx.fig(one, "fill_time_map.png", f"{one} fill time", "49%", [one]),
                      ctx.fig(three, "fill_time_map.png", f"{three} fill time", "49%", [three]))), ""]
    out += ["### Gate pressures (Fig. 10)", "",
            ctx.fig("compare_case2", "gate_pressure_compare.png", "gate pressures, one curve per gate",
                    missing=[one, three]), ""]
    branches = ctx.details.get("branches") or {}
    out += ["### Branches", "",
            f"A branch is filled when {100 * c2.BRANCH_FILLED:g} % of its fill-time nodes are wetted "
            "(branches numbered 1 to 5 from the left; their extent is read from the run's outline and "
            "vents). The row of nodes next to each branch's vent is not counted: resin is removed as it "
            "crosses the vent line, so those nodes never hold much more than half a cell of resin.", ""]
    if branches:
        headers, rows = c2.branch_table(branches)
        out += [table(headers, rows), ""]
        unfilled = [(name, b) for name, bs in branches.items() for b in bs if b["fill_time_s"] is None]
        if unfilled:
            near = max(b["dry_within_m"] for _, b in unfilled if b["dry_within_m"] is not None)
            dx = max(ctx.runs.finished(n).spacing for n in branches)
            threshold = ctx.runs.finished(next(iter(branches))).geometry.fill_threshold
            out += ["Not filled: " + ", ".join(f"{name} branch {b['branch']}" for name, b in unfilled)
                    + f". Their dry nodes all lie within {1e3 * near:.1f} mm ({near / dx:.1f} spacings) "
                    f"of the branch's end at the vent: the runs stop when {100 * threshold:g} % of "
                    "the mold is filled (simulation.fill_threshold), and the resin reaches the vents "
                    "last, so the bottom row of some branches is still dry then. The times to 50 % "
                    "wetted are defined for every branch.", ""]
        out += [ctx.fig("compare_case2", "branch_fill_times.png", "branch fill times"), ""]
    else:
        out += [f"*(not run; {how_to_run([one, three])})*", ""]
    out += ["### Centre/side gate pressure ratio", "",
            ctx.fig("compare_case2", "gate_pressure_ratio.png", "gate pressure ratio", missing=[three]), ""]
    run = runs.finished(three)
    if run is not None and c2.mean_pressure_ratio(run) is not None:
        out += [f"Time average of p_centre / mean(p_left, p_right) from {100 * c2.RATIO_FROM_FRACTION:g} % "
                f"filled to the end: {c2.mean_pressure_ratio(run):.3f} (the paper: the centre gate's "
                "pressure above the side gates').", ""]
    return out


def case3_section(ctx: Context) -> list[str]:
    runs, d = ctx.runs, ctx.details.get("capillary", {})
    out = ["## Case 3: capillary pressure (paper section 6.3, Fig. 11)", "",
           "Case 1 at 0.1 m/s with a capillary pressure p_c at the front: from eqs. 3-4 (about -424 Pa) "
           "and imposed at -0.1, -1 and -10 MPa, each run to "
           f"{_end_time(runs, c3.REFERENCE)} (until resin reaches a vent; the comparison is over the "
           "spreading front).", "",
           ctx.fig("compare_capillary", "gate_pressure_compare.png", "gate pressure, capillary sweep",
                   missing=list(c3.SWEEP)), "",
           "The -10 MPa curve sits 10 MPa below the others, so the shift itself, relative to |p_c|:", "",
           ctx.fig("compare_capillary", "gate_pressure_shift.png", "gate pressure shift over |p_c|",
                   missing=list(c3.SWEEP)), ""]
    rows = []
    for name in (c3.AUTO,) + c3.TESTED:
        s = d.get(name)
        if s is None:
            rows.append([name, "not run", "", "", ""])
            continue
        err = ((s["shift_Pa"] - s["p_c_Pa"]) / abs(s["p_c_Pa"])
               if s["shift_Pa"] is not None and s["p_c_Pa"] else None)
        rows.append([name, kpa(s["p_c_Pa"]), kpa(s["mean_Pa"]), kpa(s["shift_Pa"]),
                     f"{num(100 * err, 2)} %" if err is not None else "n/a"])
    shifts = [d[n] for n in (c3.AUTO,) + c3.TESTED if n in d]
    window = shifts[0]["window"] if shifts else None
    mean_head = "mean gate pressure" + (f" ({window[0]:.2g}-{window[1]:.2g} s)" if window else "")
    out += [table(["run", "p_c", mean_head, f"shift vs {c3.REFERENCE}", "(shift - p_c) / |p_c|"],
                  rows), ""]
    ref_mean = shifts[0]["ref_mean_Pa"] if shifts else None
    if ref_mean:
        out += [f"The reference's mean gate pressure over the window is {kpa(ref_mean)}.", ""]
    out += ["How the shift comes about: by default (capillary.method = \"background\") the solver "
            "measures its pressure from p_c, a background pressure. At the front the resin's pressure "
            "is then p_c, as the boundary condition asks, but the solver's own pressure is zero there "
            "and never negative, so the resin is never in tension. A uniform p_c is a pure pressure "
            "datum in the incompressible limit, and the flow at constant injection rate does not "
            "depend on it: the gate pressure is shifted by exactly p_c, to round-off, by construction. "
            "The check confirms that the implementation does that; it cannot fail for physical "
            "reasons.", ""]
    out += ["### The literal CSF force (-0.1 MPa)", "",
            ctx.fig("compare_capillary", "csf.png", "literal CSF run", missing=[c3.CSF, c3.REFERENCE]), "",
            ctx.fig(c3.CSF, "snapshots.png", "literal CSF snapshots", missing=[c3.CSF]), ""]
    csf = d.get(c3.CSF)
    if csf:
        s, lead = csf["shift"], csf["lead"]
        sr = ctx.all_runs[c3.CSF]
        status = sr.run.summary.get("status", sr.state)
        out += [f"With the paper's continuum-surface-force form the capillary pressure is applied as a "
                f"force on the front particles and the resin as a whole is in tension by |p_c|. The run "
                f"ended with status `{status}`"
                + (f" (max density variation {num(sr.run.summary.get('max_density_variation'))})"
                   if sr.run.summary.get("max_density_variation") is not None else "")
                + f"; its mean gate pressure is {kpa(s['shift_Pa'])} off the reference"
                + (f" ({pct((s['shift_Pa'] - s['p_c_Pa']) / abs(s['p_c_Pa']), 1)} of |p_c| from p_c)"
                   if s["shift_Pa"] is not None and s["p_c_Pa"] else "")
                + (f", and its front runs up to {100 * lead['max_depth_lead_m']:.2f} cm ahead of the "
                   f"reference's (t = {lead['at_t']:.2f} s)" if lead else "")
                + ". " + _csf_reading(csf, sr.run.spacing), ""]
    return out


def _csf_reading(csf, dx) -> str:
    """What the literal-CSF run's numbers say about the tensile instability."""
    nn, nn_ref, lead = csf.get("nn"), csf.get("nn_ref"), csf.get("lead")
    parts = []
    if nn and nn_ref:
        clumped = nn["median"] < 0.8 * nn_ref["median"]
        parts.append(f"The median distance from a resin particle to its nearest neighbour is "
                     f"{nn['median']:.2f} dx at t = {nn['t']:.2f} s against {nn_ref['median']:.2f} dx "
                     "in the reference: " + ("the particles clump, the signature of the tensile "
                                             "instability of SPH under negative pressure." if clumped else
                                             "no clumping beyond the reference's."))
    if lead:
        parts.append("Its front runs ahead of the reference's: the force on the front row pulls it on."
                     if lead["max_depth_lead_m"] > dx else
                     "The front does not run ahead of the reference's by more than a particle spacing.")
    parts.append("The background-pressure form puts no tension on the resin.")
    return " ".join(parts)


def _end_time(runs, name) -> str:
    run = runs.finished(name)
    return f"{run.final_time():.2g} s" if run is not None else "0.7 s"


def _noise_text(r) -> str:
    n, st = r.get("pressure_noise"), r.get("spacing_stats")
    out = ""
    if n:
        out += (f" In the coarse run the particle pressures scatter about their mean over 2.5 dx by "
                f"{kpa(n['rms_Pa'])} RMS (the pressure field's RMS is {kpa(n['rms_field_Pa'])}).")
    if st:
        out += (f" The resin particles are not on a relaxed lattice: the median distance to the nearest "
                f"neighbour is {st['median']:.2f} dx and 5 % are closer than {st['p5']:.2f} dx.")
    return out


def resolution_section(ctx: Context) -> list[str]:
    r = ctx.details.get("resolution")
    out = ["## Resolution", "",
           "The paper: doubling the number of particles changes the velocity and pressure fields by "
           f"less than 3 %. Here case 1 at 0.05 m/s with dx = 1 mm ({res.COARSE}) against "
           f"dx = 1 mm / sqrt 2 ({res.FINE}, twice the particles), at the snapshot nearest "
           f"{res.AT_TIME:g} s.", ""]
    if r is None:
        return out + [f"*(not run; {how_to_run(ctx.runs.missing(res.COARSE, res.FINE))})*", ""]
    p, g = r["pointwise"], r["grid"]
    gp, w = r["gate_pressure"], r["wetted"]
    out += [table(["quantity", "pointwise (Shepard onto the coarse particles)",
                   f"smoothed ({1e3 * r['cell']:g} mm grid)", "check"],
                  [["pressure, relative L2", pct(p["pressure"]), pct(g["pressure"]), "grid"],
                   ["velocity vector, relative L2", pct(p["velocity"]), pct(g["velocity"]), "grid"],
                   ["gate pressure (time series)", "", "", f"{pct(gp['rel'])}: {kpa(gp['coarse_Pa'])} "
                                                           f"vs {kpa(gp['fine_Pa'])}"],
                   ["wetted area (filled_fraction_mean)", "", "", f"{pct(w['rel'], 3)}"]]), "",
            f"Pointwise: the fine run's resin pressure and velocity are averaged onto each of the "
            f"coarse run's {p['of']} resin particles with normalised Wendland C2 weights over the fine "
            f"particles within {res.SHEPARD_RADIUS:g} coarse spacings ({p['particles']} have such "
            f"neighbours), and compared with the coarse particle's own value. Smoothed: both runs' "
            f"resin particles are averaged in {1e3 * r['cell']:g} mm cells and compared cell by cell "
            f"({g['cells']} cells hold both; {g['cells_one_run_only']} at the front hold only one "
            "run's particles and are left out). The pointwise number contains each run's "
            "particle-scale noise (the pressure of single particles scatters by several kPa, see the "
            "snapshots), which is not a difference between the two resolutions' fields; the check "
            "therefore uses the smoothed fields, which compare both "
            "runs the same way. Both are shown." + _noise_text(r), "",
            ctx.fig("resolution", "fields.png", "pressure and speed fields at both resolutions"), ""]
    overlays = [link(p, ctx.out_dir, name.replace("_compare.png", "").replace("_", " "))
                for name in ("gate_pressure_compare.png", "wetted_fraction_compare.png",
                             "front_shapes_compare.png")
                if (p := ctx.figs.get("compare_resolution", name)) is not None]
    if overlays:
        out += ["Both resolutions overlaid: " + ", ".join(overlays) + ".", ""]
    if r.get("sweep"):
        out += ["How the difference depends on the smoothing: both runs averaged alike (Wendland C2, "
                "Shepard-normalised) onto the coarse run's resin particles over a radius R:", "",
                table(["R (mm)", "pressure, relative L2", "velocity, relative L2"],
                      [[f"{1e3 * e['radius_m']:g}", pct(e["pressure"]), pct(e["velocity"])]
                       for e in r["sweep"]]), "",
                "A difference that falls as R grows is particle noise; what remains at the largest R "
                "is the difference between the two resolutions' fields (at R = 4 mm the field itself "
                "is smoothed over a good part of the gate's half width)."
                + (f" The mean resin pressure is {kpa(r['mean_pressure']['coarse_Pa'])} at the coarse "
                   f"and {kpa(r['mean_pressure']['fine_Pa'])} at the fine resolution."
                   if r.get("mean_pressure") else ""), ""]
    return out
