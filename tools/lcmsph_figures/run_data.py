"""Reading an lcmsph run directory (the output of `lcmsph run CASE --out DIR`).

    from lcmsph_figures.run_data import load_run
    run = load_run("runs/case1")
    run.series["time_s"], run.series["filled_fraction"]   # numpy arrays keyed by column name
    run.summary["status"], run.case["preform"]["porosity"]
    run.fill_time                                          # FillTimeNodes or None
    run.sensor_series                                      # sensors.csv columns, or None
    for frame in run.snapshots(): snap = run.load_snapshot(frame)

Every problem with a file raises RunDataError, whose message names the file. Optional files
that are missing (summary.json, fill_time.csv, sensors.csv, the snapshots) are not errors: load_run leaves
the matching attribute empty and adds a line to `run.notes`.
"""

from __future__ import annotations

import csv
import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .geometry import CaseGeometryError, Mold, mold_from_case
from .vtp import Snapshot, VtpError, read_pvd, read_vtp

_GATE_PRESSURE = re.compile(r"^p_(.+)_Pa$")


class RunDataError(Exception):
    """A run directory or one of its files cannot be used; the message names the file."""


@dataclass
class FillTimeNodes:
    """fill_time.csv: the lattice nodes inside the cavity and when each was first wetted
    (nan: never)."""

    x: np.ndarray  # m
    y: np.ndarray  # m
    t: np.ndarray  # s, nan where never wetted
    path: Path | None = None

    @property
    def wetted(self) -> np.ndarray:
        return np.isfinite(self.t)


@dataclass
class SnapshotFrame:
    """One entry of particles.pvd."""

    index: int
    time: float  # s
    path: Path


@dataclass
class RunData:
    path: Path
    name: str
    series: dict[str, np.ndarray]  # timeseries.csv columns by name
    columns: list[str]  # in file order
    summary: dict  # summary.json ({} if missing)
    case: dict  # case.toml
    mold: Mold
    fill_time: FillTimeNodes | None = None
    sensor_series: dict[str, np.ndarray] | None = None  # sensors.csv columns by name
    sensor_path: Path | None = None
    notes: list[str] = field(default_factory=list)
    _frames: list[SnapshotFrame] | None = None

    # ---- time series --------------------------------------------------------------------------

    @property
    def time(self) -> np.ndarray:
        return self.series["time_s"]

    @property
    def filled_fraction(self) -> np.ndarray:
        return self.series["filled_fraction"]

    def gate_pressures(self) -> list[tuple[str, np.ndarray]]:
        """(gate name, pressure in Pa) for every `p_<gate>_Pa` column, in column order."""
        out = []
        for c in self.columns:
            m = _GATE_PRESSURE.match(c)
            if m:
                out.append((m.group(1), self.series[c]))
        return out

    def first_vent_contact_time(self) -> float | None:
        """First output time with vented_volume_m2 > 0; None if never (or no such column)."""
        v = self.series.get("vented_volume_m2")
        if v is None:
            return None
        hit = np.nonzero(np.nan_to_num(v, nan=0.0) > 0.0)[0]
        return float(self.time[hit[0]]) if hit.size else None

    # ---- sensors ------------------------------------------------------------------------------

    @property
    def sensor_time(self) -> np.ndarray | None:
        """sensors.csv's time_s, s (None without sensors.csv)."""
        return None if self.sensor_series is None else self.sensor_series["time_s"]

    def sensor_pressures(self) -> list[tuple[str, np.ndarray]]:
        """(sensor name, gauge pressure in Pa, nan while dry) for every `p_<name>_Pa` column of
        sensors.csv, in column order (the order of the [[sensor]] tables); [] without it."""
        out = []
        for c in self.sensor_series or {}:
            m = _GATE_PRESSURE.match(c)
            if m:
                out.append((m.group(1), self.sensor_series[c]))
        return out

    def sensor_first_wet(self, name: str) -> float | None:
        """When resin first reached the sensor, s: summary.json's sensors.<name>.first_wet_s
        (null: never), else the first sensors.csv row with wet_<name> = 1; None if never."""
        entry = (self.summary.get("sensors") or {}).get(name)
        if isinstance(entry, dict) and "first_wet_s" in entry:
            t = entry["first_wet_s"]
            return float(t) if isinstance(t, (int, float)) and math.isfinite(t) else None
        wet = (self.sensor_series or {}).get(f"wet_{name}")
        if wet is None:
            return None
        hit = np.nonzero(np.nan_to_num(wet, nan=0.0) > 0.5)[0]
        return float(self.sensor_time[hit[0]]) if hit.size else None

    def filled_fraction_at(self, t) -> np.ndarray:
        """filled_fraction interpolated in time."""
        ok = np.isfinite(self.time) & np.isfinite(self.filled_fraction)
        return np.interp(t, self.time[ok], self.filled_fraction[ok])

    # ---- summary and case ---------------------------------------------------------------------

    def spacing(self) -> float | None:
        """Particle spacing dx, m: summary.json, else the case's sph.spacing."""
        dx = self.summary.get("spacing_m")
        if not isinstance(dx, (int, float)):
            dx = self.case.get("sph", {}).get("spacing")
        return float(dx) if isinstance(dx, (int, float)) and dx > 0 else None

    def fill_time_lower_bound(self) -> float | None:
        """A / sum(U w), s: summary.json, else computed from the case (None without velocities)."""
        t = self.summary.get("fill_time_lower_bound_s")
        if isinstance(t, (int, float)) and math.isfinite(t) and t > 0:
            return float(t)
        rate = sum(g.velocity * g.length for g in self.mold.gates if g.velocity)
        return self.mold.cavity_area() / rate if rate > 0 else None

    def final_time(self) -> float:
        """Last simulated time: summary.json's final_time_s, else the last time_s."""
        t = self.summary.get("final_time_s")
        if isinstance(t, (int, float)) and math.isfinite(t):
            return float(t)
        return float(np.nanmax(self.time))

    def time_to_fraction(self) -> dict[float, float]:
        """summary.json's time_to_fraction_s as {fraction: time}, for the fractions reached."""
        out = {}
        for k, v in (self.summary.get("time_to_fraction_s") or {}).items():
            try:
                if v is not None:
                    out[float(k)] = float(v)
            except (TypeError, ValueError):
                pass
        return dict(sorted(out.items()))

    # ---- snapshots ----------------------------------------------------------------------------

    def snapshots(self) -> list[SnapshotFrame]:
        """The snapshots listed in particles.pvd (else particles/snapshot_*.vtp), in time order,
        then particles/last_good.vtp if a divergence left one. Times are nan where only the
        file itself holds them (load_snapshot reads them)."""
        if self._frames is None:
            pvd = self.path / "particles.pvd"
            if pvd.is_file():
                try:
                    frames = read_pvd(pvd)
                except (OSError, VtpError) as e:
                    raise RunDataError(f"cannot read {pvd}: {e}") from None
                self._frames = [SnapshotFrame(i, t, p) for i, (t, p) in enumerate(frames)]
            else:
                files = sorted((self.path / "particles").glob("snapshot_*.vtp"))
                self._frames = [SnapshotFrame(i, math.nan, p) for i, p in enumerate(files)]
            last_good = self.path / "particles" / "last_good.vtp"  # written after a divergence
            if last_good.is_file() and all(f.path.name != last_good.name for f in self._frames):
                self._frames.append(SnapshotFrame(len(self._frames), math.nan, last_good))
        return list(self._frames)

    def load_snapshot(self, frame: SnapshotFrame | int) -> Snapshot:
        if isinstance(frame, int):
            frame = self.snapshots()[frame]
        t = frame.time if math.isfinite(frame.time) else None
        try:
            return read_vtp(frame.path, t)
        except OSError as e:
            raise RunDataError(f"cannot read {frame.path}: {e.strerror or e}") from None
        except VtpError as e:
            raise RunDataError(str(e)) from None


# ---- readers ------------------------------------------------------------------------------------

def read_csv_columns(path: Path, notes: list[str] | None = None) -> tuple[list[str], dict]:
    """Columns of a CSV file of numbers with a header row, as float arrays keyed by name.

    A short last row (a file still being written) is dropped with a note; other malformed rows
    raise RunDataError."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as e:
        raise RunDataError(f"cannot read {path}: {e.strerror or e}") from None
    except (UnicodeDecodeError, csv.Error) as e:
        raise RunDataError(f"cannot read {path}: {e}") from None
    if not rows:
        raise RunDataError(f"{path} is empty (no header row)")
    header = [c.strip() for c in rows[0]]
    body = rows[1:]
    if body and len(body[-1]) < len(header):
        if notes is not None:
            notes.append(f"{path}: incomplete last row dropped")
        body = body[:-1]
    values = np.empty((len(body), len(header)))
    for i, row in enumerate(body):
        if len(row) != len(header):
            raise RunDataError(f"{path} line {i + 2}: {len(row)} values, header has "
                               f"{len(header)}")
        try:
            values[i] = [float(c) for c in row]
        except ValueError:
            bad = next(k for k, c in enumerate(row) if not _is_number(c))
            raise RunDataError(f"{path} line {i + 2}: {header[bad]} = {row[bad][:40]!r} is not a "
                               "number") from None
    return header, {name: values[:, j].copy() for j, name in enumerate(header)}


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def _read_case(path: Path) -> dict:
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise RunDataError(f"cannot read {path}: {e.strerror or e}") from None
    except tomllib.TOMLDecodeError as e:
        raise RunDataError(f"cannot read {path}: not valid TOML ({e})") from None


def _read_summary(path: Path) -> dict:
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise RunDataError(f"cannot read {path}: {e.strerror or e}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise RunDataError(f"cannot read {path}: not valid JSON ({e})") from None
    if not isinstance(data, dict):
        raise RunDataError(f"{path}: not a JSON object")
    return data


def read_fill_time(path: Path) -> FillTimeNodes:
    names, cols = read_csv_columns(path)
    missing = [c for c in ("x_m", "y_m", "fill_time_s") if c not in cols]
    if missing:
        raise RunDataError(f"{path}: no column {', '.join(missing)}")
    x, y, t = cols["x_m"], cols["y_m"], cols["fill_time_s"]
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise RunDataError(f"{path}: x_m and y_m must be finite")
    return FillTimeNodes(x, y, t, path)


def read_sensors(path: Path, notes: list[str]) -> dict[str, np.ndarray]:
    """sensors.csv: time_s, then p_<name>_Pa and wet_<name> for each sensor."""
    _, cols = read_csv_columns(path, notes)
    if "time_s" not in cols:
        raise RunDataError(f"{path}: no column time_s")
    return cols


def _sensors_path(path: Path) -> Path | None:
    """sensors.csv, else the sensors.csv.partial of a run that has not ended; None if neither."""
    for name in ("sensors.csv", "sensors.csv.partial"):
        if (path / name).is_file():
            return path / name
    return None


def load_run(path: Path | str) -> RunData:
    """Read a run directory: timeseries.csv and case.toml (required), summary.json,
    fill_time.csv and sensors.csv (optional). Snapshots are listed and read on demand."""
    path = Path(path)
    if not path.exists():
        raise RunDataError(f"run directory {path} does not exist")
    if not path.is_dir():
        raise RunDataError(f"{path} is not a directory")
    notes: list[str] = []
    ts = path / "timeseries.csv"
    if not ts.is_file() and (path / "timeseries.csv.partial").is_file():
        # An interrupted (or running, or killed) run: its rows so far.
        ts = path / "timeseries.csv.partial"
        notes.append(f"{path}: the run has not ended (timeseries.csv.partial): figures of its first part")
    if not ts.is_file():
        raise RunDataError(f"no timeseries.csv in {path} (not an lcmsph run directory?)")
    columns, series = read_csv_columns(ts, notes)
    for needed in ("time_s", "filled_fraction"):
        if needed not in series:
            raise RunDataError(f"{ts}: no column {needed}")
    if len(series["time_s"]) == 0:
        raise RunDataError(f"{ts}: no data rows")
    case_path = path / "case.toml"
    if not case_path.is_file():
        raise RunDataError(f"no case.toml in {path}")
    case = _read_case(case_path)
    try:
        mold = mold_from_case(case)
    except CaseGeometryError as e:
        raise RunDataError(f"{case_path}: {e}") from None
    summary_path = path / "summary.json"
    summary = {}
    if summary_path.is_file():
        summary = _read_summary(summary_path)
    else:
        notes.append(f"no summary.json in {path} (run not finished?)")
    ft_path = path / "fill_time.csv"
    fill_time = read_fill_time(ft_path) if ft_path.is_file() else None
    sensor_path = _sensors_path(path)
    sensor_series = read_sensors(sensor_path, notes) if sensor_path else None
    return RunData(path=path, name=path.resolve().name, series=series, columns=columns,
                   summary=summary, case=case, mold=mold, fill_time=fill_time,
                   sensor_series=sensor_series, sensor_path=sensor_path, notes=notes)
