"""The state of each study's run directory under runs/reproduction: finished (usable by the
checks), unfinished (still running, stopped, or ended abnormally), or missing.

A finished run is one whose summary.json status is one the runner caches ("filled", "end_time").
Unfinished runs are still loaded where their files can be read, so that the report can show what a
run that ended abnormally did (the literal-CSF demonstration may)."""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from . import runner

from lcmsph_figures.run_data import RunData, RunDataError, load_run

ROOT = Path(__file__).resolve().parent.parent.parent  # the repository

RUN_COMMAND = "/usr/bin/python3 tools/reproduce.py"


@dataclass
class StudyRun:
    study: object  # studies.Study
    path: Path
    run: RunData | None  # None where nothing could be read
    state: str  # "finished", "running or stopped", "ended: <status>", "missing", "unreadable"
    detail: str = ""
    stale: bool = False  # finished, but the case file or the overrides changed since

    @property
    def finished(self) -> bool:
        return self.state == "finished"

    @property
    def name(self) -> str:
        return self.study.name

    def status_text(self) -> str:
        if self.finished:
            s = self.run.summary.get("status", "?")
            return s + (" (stale: case or overrides changed since)" if self.stale else "")
        return self.state + (f", {self.detail}" if self.detail else "")


def how_to_run(names) -> str:
    return f"`{RUN_COMMAND} --only {' '.join(names)}`"


def _stale(study, path: Path) -> bool:
    try:
        with open(path / runner.STAMP) as f:
            stamp = json.load(f)
    except (OSError, ValueError):
        return False  # no stamp: a run made by hand, or the runner has not written it yet
    try:
        return stamp != runner.stamp_of(study, str(ROOT))
    except OSError:
        return False


def load_study_run(study, runs_dir) -> StudyRun:
    path = Path(runs_dir) / study.name
    if not (path / "timeseries.csv").is_file():
        return StudyRun(study, path, None, "missing")
    try:
        run = load_run(path)
    except RunDataError as e:
        return StudyRun(study, path, None, "unreadable", str(e))
    status = run.summary.get("status")
    if not run.summary:
        t = float(run.time[-1]) if run.time.size else 0.0
        return StudyRun(study, path, run, "running or stopped", f"t = {t:.3g} s so far")
    if status not in runner.FINISHED:
        message = run.summary.get("message") or ""
        return StudyRun(study, path, run, f"ended: {status}", message[:120])
    return StudyRun(study, path, run, "finished", stale=_stale(study, path))


def load_study_runs(studies, runs_dir) -> dict[str, StudyRun]:
    return {s.name: load_study_run(s, runs_dir) for s in studies}


class Runs:
    """The study runs by name, with the helpers the check modules share."""

    def __init__(self, by_name: dict[str, StudyRun]):
        self.by_name = by_name

    def __getitem__(self, name) -> StudyRun:
        return self.by_name[name]

    def __contains__(self, name) -> bool:
        return name in self.by_name

    def finished(self, name) -> RunData | None:
        sr = self.by_name.get(name)
        return sr.run if sr is not None and sr.finished else None

    def missing(self, *names) -> list[str]:
        """The names among `names` with no finished run (unknown names count as missing)."""
        return [n for n in names if self.finished(n) is None]

    def values(self):
        return self.by_name.values()


def relative(path, base) -> str:
    return os.path.relpath(path, base).replace(os.sep, "/")
