"""Every figure of the report: plot_run per study into figures/<study>/, compare_runs overlays into
figures/compare_<name>/, and the report's own figures. Returns what was written, by key, so that
the sections can link what exists and say "not run" for the rest."""
from __future__ import annotations

import sys
import traceback
import warnings
from pathlib import Path

from lcmsph_figures.compare import compare_runs
from lcmsph_figures.figures import plot_run

from . import checks_case1 as c1
from . import checks_case2 as c2
from . import checks_case3 as c3
from . import resolution as res

OVERLAYS = {  # compare_<name>: the studies, the reference first
    "case1": c1.VELOCITY_RUNS,
    "case2": (c2.ONE, c2.THREE),
    "capillary": c3.SWEEP,
    "resolution": (res.COARSE, res.FINE),
}


def clean_figures(fig_root: Path):
    """Remove the previous figures (only PNG and JSON files, and the folders left empty), so that
    a study no longer run leaves no stale figure behind."""
    if not fig_root.is_dir():
        return
    for p in sorted(fig_root.rglob("*"), reverse=True):
        if p.is_file() and p.suffix in (".png", ".json"):
            p.unlink()
        elif p.is_dir() and not any(p.iterdir()):
            p.rmdir()


class Figures:
    def __init__(self, fig_root: Path, log):
        self.root = fig_root
        self.files: dict[tuple[str, str], Path] = {}
        self.notes: list[str] = []
        self._log = log

    def add(self, key, path):
        if callable(path):
            path = self.attempt("/".join(key), path)
        if path is not None:
            self.files[key] = Path(path)
            self._log(path)

    def get(self, study_or_group, name):
        return self.files.get((study_or_group, name))

    def attempt(self, what, fn):
        """fn(), or None with the error on stderr: one figure that cannot be drawn must not stop
        the others."""
        try:
            return fn()
        except Exception as e:  # noqa: BLE001
            print(f"report: could not draw {what}: {type(e).__name__}: {e}", file=sys.stderr)
            traceback.print_exc(file=sys.stderr)
            self.notes.append(f"{what}: {type(e).__name__}: {e}")
            return None


def make_figures(runs, all_runs, fig_root: Path, details: dict, log) -> Figures:
    """runs: study_runs.Runs (finished only are plotted, except the literal-CSF demonstration);
    details: what the checks computed (for the report's own figures)."""
    figs = Figures(fig_root, log)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # matplotlib layout chatter
        for sr in all_runs.values():
            show = sr.finished or (sr.name == c3.CSF and sr.run is not None and sr.run.summary)
            if not show:
                continue
            got = figs.attempt(f"the figures of {sr.name}",
                               lambda sr=sr: plot_run(sr.run, fig_root / sr.name, sr.name))
            if got is None:
                continue
            files, notes = got
            figs.notes += [f"{sr.name}: {n}" for n in notes]
            for f in files:
                figs.add((sr.name, f.name), f)
        for group, names in OVERLAYS.items():
            present = [n for n in names if runs.finished(n) is not None]
            if len(present) < 2 or present[0] != names[0]:
                continue
            got = figs.attempt(f"compare_{group}", lambda present=present, group=group: compare_runs(
                [runs.finished(n) for n in present], present, fig_root / f"compare_{group}"))
            if got is None:
                continue
            files, notes, _, _ = got
            figs.notes += [f"compare_{group}: {n}" for n in notes]
            for f in files:
                figs.add((f"compare_{group}", f.name), f)
        _own_figures(runs, all_runs, fig_root, details, figs)
    return figs


def _own_figures(runs, all_runs, fig_root, details, figs):
    case1 = sorted((n for n in c1.VELOCITY_RUNS if runs.finished(n) is not None),
                   key=lambda n: runs.finished(n).mold.gates[0].velocity or 0.0)  # slowest first
    if case1:
        d = fig_root / "compare_case1"
        figs.add(("compare_case1", "wetted_fraction_scaled.png"), lambda:
                 c1.plot_wetted_fraction_scaled([runs.finished(n) for n in case1], case1,
                                                d / "wetted_fraction_scaled.png"))
        figs.add(("compare_case1", "gate_pressure_theory.png"), lambda:
                 c1.plot_gate_pressure_theory([runs.finished(n) for n in case1], case1,
                                              d / "gate_pressure_theory.png"))
    branches = details.get("branches") or {}
    if branches:
        figs.add(("compare_case2", "branch_fill_times.png"), lambda:
                 c2.plot_branch_fill_times(branches, fig_root / "compare_case2" / "branch_fill_times.png"))
    three = runs.finished(c2.THREE)
    if three is not None and c2.pressure_ratio(three) is not None:
        figs.add(("compare_case2", "gate_pressure_ratio.png"), lambda:
                 c2.plot_pressure_ratio(three, c2.THREE,
                                        fig_root / "compare_case2" / "gate_pressure_ratio.png"))
    ref = runs.finished(c3.REFERENCE)
    if ref is not None:
        shifted = {n: runs.finished(n) for n in (c3.AUTO,) + c3.TESTED if runs.finished(n) is not None}
        if shifted:
            figs.add(("compare_capillary", "gate_pressure_shift.png"), lambda:
                     c3.plot_shift(shifted, ref, fig_root / "compare_capillary" / "gate_pressure_shift.png"))
        csf = all_runs.get(c3.CSF)
        if csf is not None and csf.run is not None and csf.run.gate_pressures():
            figs.add(("compare_capillary", "csf.png"), lambda:
                     c3.plot_csf(csf.run, ref, fig_root / "compare_capillary" / "csf.png"))
    if details.get("resolution") is not None:
        figs.add(("resolution", "fields.png"), lambda:
                 res.plot_fields(runs.finished(res.COARSE), details["resolution"],
                                 fig_root / "resolution" / "fields.png"))

