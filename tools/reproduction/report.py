"""docs/reproduction/REPORT.md: the paper's section 6 studies, reproduced from the runs in
runs/reproduction (tools/reproduction/studies.py), checked, and drawn.

    write_report(studies.STUDIES, "runs/reproduction", "docs/reproduction")

prints one `wrote PATH` line per file. A study whose run is missing or unfinished gives "not run"
rows and the command that runs it; nothing here runs a simulation."""
from __future__ import annotations

import datetime
import os
import sys
import traceback
from pathlib import Path

from . import checks_case1 as c1
from . import checks_case2 as c2
from . import checks_case3 as c3
from . import resolution as res
from . import sections
from .figures_all import clean_figures, make_figures
from .markdown import (ERROR, FAIL, NOT_RUN, PASS, SHOWN, Check, Reading, cases_link, num,
                       seconds, table)
from .study_runs import RUN_COMMAND, Runs, how_to_run, load_study_runs


PAPER_VENT_FRACTION = 0.58  # docs/cases.md, case 1: resin first reaches a vent at about 58 % filled


def machine() -> str:
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cores} cores ({model})"


def guarded(what, fn, default):
    """fn(), or `default` and a traceback on stderr if it raises: one broken check (a run with
    unexpected files) must not stop the rest of the report."""
    try:
        return fn()
    except Exception as e:  # noqa: BLE001
        print(f"report: error in {what}: {type(e).__name__}: {e}", file=sys.stderr)
        traceback.print_exc(file=sys.stderr)
        return default(f"error in the check ({type(e).__name__}: {e}); see stderr")


def error_rows(title):
    return lambda message: [Check(title, message, "", ERROR)]


def vent_details(runs) -> dict:
    out = {}
    for n in c1.CHECKED:
        run = runs.finished(n)
        if run is not None:
            v = c1.wetted_fraction_deviation(run)
            v["front"] = c1.front_extent_at(run, v["t_vent"]) if v["t_vent"] is not None else None
            out[n] = v
    return out


def compute_checks(runs, all_runs) -> tuple[dict, dict]:
    """The Checks table's rows by section, and what the sections and figures need."""
    d = {}
    rows = {"case 1": [], "case 2": [], "case 3": [], "resolution": []}
    rows["case 1"] += guarded("case 1 wetted fraction", lambda: c1.wetted_fraction_checks(runs),
                              error_rows("case 1: wetted fraction"))
    d["vent"] = guarded("case 1 vent contact", lambda: vent_details(runs), lambda m: {})
    for key, what, fn in (("gate_pressure", "case 1: gate pressure", c1.gate_pressure_checks),
                          ("front", "case 1: front shapes (Fig. 7)", c1.front_shape_checks)):
        r, d[key] = guarded(what, lambda fn=fn: fn(runs), lambda m, w=what: (error_rows(w)(m), None))
        rows["case 1"] += r
    d["branches"] = guarded("case 2 branches", lambda: c2.branch_results(runs), lambda m: {})
    rows["case 2"] = guarded("case 2", lambda: c2.branch_checks(runs, d["branches"]),
                             error_rows("case 2"))
    rows["case 3"], d["capillary"] = guarded(
        "case 3", lambda: c3.capillary_checks(runs, all_runs), lambda m: (error_rows("case 3")(m), {}))
    rows["resolution"], d["resolution"] = guarded(
        "resolution", lambda: res.resolution_checks(runs), lambda m: (error_rows("resolution")(m), None))
    return rows, d


def intro(studies, all_runs, out_dir) -> list[str]:
    out = ["# Reproduction of the paper's section 6", "",
           "This report reproduces the studies of the paper's section 6 with lcmsph: the single-gate "
           "mold (case 1, Figs. 4-7), the comb mold with one gate and with three (case 2, Figs. 8-10) "
           "and the capillary pressure at the front (case 3, Fig. 11), plus the paper's resolution "
           f"statement (the cases are defined in {cases_link(out_dir)}). It was generated on a machine "
           f"with {machine()} on {datetime.date.today().isoformat()} by `make reproduce`, which runs "
           f"`{RUN_COMMAND}`: the runs are cached in runs/reproduction/ (a run is reused while its case "
           "file and overrides are unchanged), so a second call only redraws the figures and this "
           "report. Pictures first, the numbers behind them; the Checks table says what is tested.", ""]
    pending = [sr for sr in all_runs.values() if not sr.finished]
    if pending:
        out += ["**Not all studies have finished runs**: "
                + "; ".join(f"`{sr.name}` ({sr.status_text()})" for sr in pending)
                + f". Their checks say \"not run\". Run them with {how_to_run([s.name for s in pending])} "
                "(or `make reproduce` for everything), then run it again to redraw this report.", ""]
    stale = [sr.name for sr in all_runs.values() if sr.finished and sr.stale]
    if stale:
        out += ["**Stale runs** (their case file or overrides changed since they ran; `make reproduce` "
                "reruns them): " + ", ".join(f"`{n}`" for n in stale) + ".", ""]
    return out


def checks_table(rows: dict) -> list[str]:
    all_rows = [c for section in rows.values() for c in section]
    counts = {r: sum(c.result == r for c in all_rows) for r in (PASS, FAIL, SHOWN, NOT_RUN, ERROR)}
    return ["## Checks", "",
            f"{counts[PASS]} PASS, {counts[FAIL]} FAIL, {counts[SHOWN]} shown (not tested), "
            f"{counts[NOT_RUN]} not run" + (f", {counts[ERROR]} could not be computed"
                                            if counts[ERROR] else "")
            + ". Every value is computed from the run files.", "",
            table(["check", "value", "expected", "result"], [c.row() for c in all_rows]), ""]


def per_second(v) -> str:
    return f"{v / 1e6:.2f}e6" if isinstance(v, (int, float)) and v > 0 else "n/a"


def runs_table(studies, all_runs) -> list[str]:
    rows = []
    for s in studies:
        sr = all_runs[s.name]
        run = sr.run
        summ = run.summary if run is not None else {}
        sim = run.final_time() if run is not None else None
        dx = run.spacing if run is not None else s.spacing
        rows.append([f"`{s.name}`", s.purpose, f"{1e3 * dx:.3g}",
                     num(summ.get("particles_max")), num(summ.get("steps")),
                     f"{sim:.3g} s" if sim is not None else "",
                     seconds(summ.get("wall_s")), per_second(summ.get("particle_steps_per_s")),
                     sr.status_text() if run is not None else f"not run ({how_to_run([s.name])})"])
    return ["## Runs", "",
            table(["study", "purpose", "spacing (mm)", "particles (max)", "steps", "simulated time",
                   "wall time", "particle-steps/s", "status"], rows), "",
            resolution_line(studies), ""]


def study_end_time(study) -> str | None:
    return next((x.split("=", 1)[1] for x in study.sets if x.startswith("simulation.end_time=")), None)


def resolution_line(studies) -> str:
    from . import studies as st
    paper = [s.name for s in studies if abs(s.spacing - st.PAPER_SPACING) < 1e-12]
    finer = [s.name for s in studies if s.spacing < st.PAPER_SPACING - 1e-12]
    coarser = [s.name for s in studies if s.spacing > st.PAPER_SPACING + 1e-12]
    slow = next((s for s in studies if s.name == "case1_u0005"), None)
    text = (f"At the paper's resolution (1 mm): {', '.join(paper)}. Finer: {', '.join(finer) or 'none'} "
            "(the resolution study, to 1 s). ")
    if coarser:
        text += (f"Coarser: {', '.join(coarser)} at {1e3 * st.COMB_SPACING:g} mm, because the comb mold at "
                 "1 mm needs about 1.4e10 particle-steps with one gate (over an hour and a half per run "
                 "on this machine); 2 mm keeps 5 particles across each 1 cm branch and 6 across a "
                 "cavity. ")
    if slow is not None and study_end_time(slow):
        text += (f"case1_u0005 runs only to {study_end_time(slow)} s of the some 40 s a full fill takes at "
                 "0.005 m/s (8e9 particle-steps): far enough for the front's centre to pass the depth at "
                 "which Fig. 7 compares the fronts. ")
    text += (f"The capillary runs stop at {st.CAPILLARY_END:g} s: they are compared while the front "
             "spreads, until resin first reaches a vent. ")
    text += ("The runs were made two at a time, one OpenMP thread each, on the 2-core machine while it "
             "also built and tested other work, so their wall times and particle-steps/s are pessimistic; "
             "the README's Throughput section has the benchmark figures. The comb runs use the Wendland "
             "C2 kernel (the case files say why: with the quartic, particles paired up where fronts meet "
             "around the cavities and the run diverged at 2.5 mm).")
    return text


def differences(rows: dict, details: dict) -> list[str]:
    out = ["## Where this differs from the paper", ""]
    gp = details.get("gate_pressure") or {}
    if gp:
        fr = ", ".join(f"{n}: {100 * g['concavity']['concave_fraction']:.0f} %" for n, g in gp.items()
                       if g["concavity"])
        out.append("- **The gate pressure rises like a logarithm, not an exponential** (Fig. 6). The "
                   "paper calls the rise \"nearly exponential\"; the simulated rise is concave over the "
                   f"spreading phase ({fr} of it) and follows the radial Darcy solution for a spreading "
                   "half disc, p ~ ln(r_f / r_0) with r_f ~ t^1/2. An exponential (convex) rise is not "
                   "what Darcy flow at constant injection rate gives before the front reaches a vent.")
    late = {n: v for n, v in (details.get("vent") or {}).items()
            if v["f_vent"] is not None and abs(v["f_vent"] - PAPER_VENT_FRACTION) > 0.03}
    if late:
        parts = []
        for name, v in late.items():
            text = f"{name} at {100 * v['f_vent']:.0f} % filled (t = {v['t_vent']:.3g} s"
            if v.get("front"):
                text += (f"; the front {100 * v['front']['width_m']:.1f} cm wide and "
                         f"{100 * v['front']['depth_m']:.1f} cm deep, where a half disc that deep "
                         f"would fill {100 * v['front']['half_disc_fraction']:.0f} %")
            parts.append(text + ")")
        wide = all(v.get("front") and v["front"]["width_m"] > 2.0 * v["front"]["depth_m"]
                   for v in late.values())
        out.append(f"- **First vent contact later in the fill** than the paper's about "
                   f"{100 * PAPER_VENT_FRACTION:.0f} %: " + "; ".join(parts) + ". "
                   + ("The paper's figure is about the area of a half disc reaching the bottom vent; "
                      "the simulated front is wider than deep when it gets there (it keeps some of the "
                      "gate's 2 cm width), so more of the mold is wet at first contact." if wide else ""))
    out.append("- **Capillary pressure as a pressure datum.** The paper applies p_c as a surface force "
               "(CSF) on the front. With imposed values of -0.1 to -10 MPa that puts the resin in "
               "tension by |p_c|, which SPH does not hold (the tensile instability; see the "
               f"`{c3.CSF}` run in case 3); the default here measures the solver's pressure from p_c instead "
               "(capillary.method = \"background\"), which gives the paper's result (the gate pressure "
               "lowered by |p_c|) exactly, by construction.")
    out.append("- **The comb mold is a reconstruction** (the paper gives no dimensions for its parts) and "
               "is run at 2 mm rather than 1 mm, with the Wendland C2 kernel (see Runs). Its lattice keeps "
               "nodes a quarter spacing off every vertical edge (the branch edges lie at half spacings), "
               "which is not mirror-symmetric about x = 4 cm: the left and right branches fill slightly "
               "differently. Its walls are fitted to its edges (the first layer half a spacing behind each "
               "face), and its filled fraction levels off at 98.5-98.8 % (after peaks of 99.1-99.8 %) with every node of the fill-time "
               "map wetted, so its runs stop at their end time rather than at the 99.9 % they ask for; the "
               "branch fill times below are read from the fill-time map.")
    out.append("- **The particle pressures are noisy.** Their RMS scatter about a smooth radial Darcy "
               "profile is about half the field's RMS (5.6 kPa against 12.3 kPa in case1_u005 at 1 s), "
               "which is what fails the pointwise resolution check, while the gate pressure (a mean over "
               "the gate) and the wetted area agree within 2 %. Two sources: the weakly compressible "
               "pressure follows each particle's density, so density fluctuations of a few 0.01 % "
               "(acoustic, and from particle disorder) are kPa of pressure; and the particles cluster in "
               "this drag-dominated flow (median nearest-neighbour distance 0.75 dx, 15 % of them closer "
               "than dx/2; with Wendland C2 on the comb 7-11 %). Particle shifting (sph.shifting = 2, "
               "measured on the same case to 1 s) cuts the close pairs to 4.6 % but the scatter only to "
               "5.1 kPa, so most of the noise is the density's. The density filter (sph.density_filter = "
               "\"mls\", off by default) removes it: measured on these two runs' cases, the scatter falls to "
               "0.11 kPa, the pressure field's difference on the 2 mm grid to 3.3 % and the velocity's to "
               "5.3 %. It is off by default because it lowers the outflow through the vents by 0.7-0.9 % of "
               "the cavity ([numerics.md](../numerics.md), \"Pressure noise\"). The Darcy solver has no "
               "artificial compressibility and no such noise.")
    fails = [c for section in rows.values() for c in section if c.result == FAIL]
    for c in fails:
        out.append(f"- **Check failed: {c.name}**: {c.value} (expected {c.expected}). "
                   + failure_reading(c.reading, details))
    if not fails:
        out.append("- No check failed on the runs that exist.")
    return out + [""]


def failure_reading(reading: Reading | None, details: dict) -> str:
    """What a failed check most likely means (the reading, not an excuse); "" without one."""
    if reading is Reading.FRONT_FLANK:
        return ("The largest difference sits on the front's flank, where the front runs nearly along the "
                "gate's normal, so that a sideways offset of a fraction of a particle spacing is a large "
                "difference in depth; the RMS and the difference away from the flanks (in the value) "
                "say how alike the fronts are.")
    if reading is Reading.BRANCH_ORDER:
        return ("The branch order depends on how the resin splits around the cavities; at 2 mm a "
                "branch is 5 particles wide, so the order of branches that fill within a few "
                "hundredths of a second of each other is within the resolution's noise.")
    if reading is Reading.PRESSURE_RATIO:
        return ("The paper's comb dimensions are unknown; the ratio depends on how the resin paths "
                "from each gate around the cavities into the branches compare in this reconstruction.")
    if reading is Reading.BRANCH_SPREAD:
        b = details.get("branches") or {}
        text = ("Branches counted as not filled (their bottom row, at the vent, still dry when the run "
                "stops at its fill threshold) leave the spread undefined; see the branch table.")
        if c2.ONE in b and c2.THREE in b:
            h1, h3 = c2.spread(b[c2.ONE], "half_time_s"), c2.spread(b[c2.THREE], "half_time_s")
            if h1 is not None and h3 is not None:
                text += (f" At 50 % wetted, defined for every branch, the spread is {h3:.2f} s with three "
                         f"gates against {h1:.2f} s with one. Running the comb studies past the fill "
                         "threshold (e.g. simulation.fill_threshold = 0.999) should give the last rows "
                         "time to fill.")
        return text
    if reading is Reading.RESOLUTION_FIELDS:
        r = details.get("resolution") or {}
        sweep = r.get("sweep") or []
        text = ("The difference falls as both fields are smoothed over a larger radius (particle "
                "noise)")
        if sweep:
            last = sweep[-1]
            text += (f", to {100 * last['pressure']:.1f} % (pressure) and {100 * last['velocity']:.1f} % "
                     f"(velocity) at R = {1e3 * last['radius_m']:g} mm" +
                     (", still above the paper's 3 %" if max(last["pressure"], last["velocity"]) >= 0.03
                      else ""))
        agree = [label for label, key in (("gate pressure", "gate_pressure"), ("wetted area", "wetted"))
                 if (r.get(key) or {}).get("rel") is not None and r[key]["rel"] < res.TOLERANCE]
        return (text + "; see the Resolution section."
                + (f" The {' and the '.join(agree)} agree within {100 * res.TOLERANCE:g} %."
                   if agree else ""))
    return ""


def write_report(studies, runs_dir, out_dir) -> Path:
    out_dir = Path(out_dir)
    fig_root = out_dir / "figures"
    all_runs = load_study_runs(studies, runs_dir)
    runs = Runs(all_runs)
    clean_figures(fig_root)

    def log(path):
        print(f"wrote {path}", flush=True)

    rows, details = compute_checks(runs, all_runs)
    figs = make_figures(runs, all_runs, fig_root, details, log)
    ctx = sections.Context(runs, all_runs, figs, out_dir, details)
    lines = intro(studies, all_runs, out_dir) + checks_table(rows)
    for what, fn in (("case 1", sections.case1_section), ("case 2", sections.case2_section),
                     ("case 3", sections.case3_section), ("resolution", sections.resolution_section)):
        lines += guarded(f"the {what} section", lambda fn=fn: fn(ctx),
                         lambda m, w=what: [f"## {w}", "", f"*(this section could not be written: {m})*", ""])
    lines += runs_table(studies, all_runs) + differences(rows, details)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "REPORT.md"
    path.write_text("\n".join(lines).rstrip() + "\n")
    log(path)
    return path
