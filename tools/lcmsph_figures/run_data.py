"""Reading an lcmsph run directory (the output of `lcmsph run CASE --out DIR`).

    from lcmsph_figures.run_data import load_run
    run = load_run("runs/case1")
    run.series["time_s"], run.series["filled_fraction"]   # numpy arrays keyed by column name
    run.summary["status"], run.geometry.preform.porosity, run.spacing
    run.fill_time                                          # FillTimeNodes or None
    run.sensor_series                                      # sensors.csv columns, or None
    run.dry_spots, run.dry_spot_nodes                      # summary.json's dry_spots, dry_spots.csv
    for frame in run.snapshots(): snap = run.load_snapshot(frame)

Every problem with a file raises RunDataError, whose message names the file. timeseries.csv and
geometry.json (the mold and the case's numbers, as the run resolved them) are required: the case
file itself is read by lcmsph only. Optional files that are missing (summary.json, fill_time.csv,
sensors.csv, the snapshots) are not errors: load_run leaves the matching attribute empty and adds a
line to `run.notes`. The dry spots only annotate figures,
so a malformed summary.json entry or dry_spots.csv is left out with a note instead of an error.
"""

from __future__ import annotations

import csv
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .geometry import CaseGeometry, GeometryError, Mold, geometry_from_json
from .vtp import Snapshot, VtpError, read_pvd, read_vtp

_GATE_PRESSURE = re.compile(r"^p_(.+)_Pa$")


def pressure_column(name: str) -> str:
    """The column of a gate's (timeseries.csv) or a sensor's (sensors.csv) pressure."""
    return f"p_{name}_Pa"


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
class DrySpot:
    """One entry of summary.json's dry_spots: a pocket of air the resin closed round. `number`
    counts from 1 for the figures; dry_spots.csv's `spot` column is `number - 1`."""

    number: int
    formed: float  # s
    centroid: tuple[float, float]  # m, of its nodes when it was trapped
    area: float  # m^2, at the end of the run
    pressure: float  # Pa relative to ambient, of its air at the end
    max_area: float  # m^2
    filled: float | None  # s; None if it lasted to the end
    area_history: np.ndarray  # (n, 2): t in s, area in m^2
    pressure_history: np.ndarray  # (n, 2): t in s, pressure in Pa

    def exists_at(self, t: float) -> bool:
        return self.formed <= t and (self.filled is None or self.filled > t)

    def area_at(self, t: float) -> float:
        """Area at time t, m^2, linear between the recorded samples (the end value without)."""
        return _history_at(self.area_history, t, self.area)

    def pressure_at(self, t: float) -> float:
        """Air pressure relative to ambient at time t, Pa, as area_at."""
        return _history_at(self.pressure_history, t, self.pressure)


def _history_at(history: np.ndarray, t: float, fallback: float) -> float:
    ok = np.isfinite(history).all(axis=1) if history.size else np.zeros(0, dtype=bool)
    if not ok.any():
        return fallback
    return float(np.interp(t, history[ok, 0], history[ok, 1]))


@dataclass
class DrySpotNodes:
    """dry_spots.csv: the lattice nodes (those of fill_time.csv) inside each dry spot that lasted
    to the end; spot is the index into summary.json's dry_spots."""

    x: np.ndarray  # m
    y: np.ndarray  # m
    spot: np.ndarray  # int
    path: Path | None = None

    def of_spot(self, index: int) -> tuple[np.ndarray, np.ndarray]:
        keep = self.spot == index
        return self.x[keep], self.y[keep]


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
    series_path: Path  # timeseries.csv, or the .partial of a run that has not ended
    summary: dict  # summary.json ({} if missing)
    geometry: CaseGeometry  # geometry.json
    fill_time: FillTimeNodes | None = None
    sensor_series: dict[str, np.ndarray] | None = None  # sensors.csv columns by name
    sensor_path: Path | None = None
    dry_spots: list[DrySpot] = field(default_factory=list)  # summary.json's dry_spots
    dry_spot_nodes: DrySpotNodes | None = None  # dry_spots.csv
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

    def vent_closings(self) -> list[tuple[str, float]]:
        """(vent name, time it was clamped shut) from summary.json's "vents", in time order."""
        out = []
        for name, v in (self.summary.get("vents") or {}).items():
            t = v.get("closed_at_s") if isinstance(v, dict) else None
            if isinstance(t, (int, float)) and math.isfinite(t):
                out.append((str(name), float(t)))
        return sorted(out, key=lambda item: item[1])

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

    # ---- geometry and summary -----------------------------------------------------------------

    @property
    def mold(self) -> Mold:
        return self.geometry.mold

    @property
    def spacing(self) -> float:
        """Particle spacing dx, m."""
        return self.geometry.spacing

    def fill_time_lower_bound(self) -> float | None:
        """A / sum(U w), s: summary.json, else from the gates' velocities (None without)."""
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


def _read_json_object(path: Path) -> dict:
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


def read_dry_spots(summary: dict, path: Path, notes: list[str]) -> list[DrySpot]:
    """summary.json's dry_spots (none if the key is missing: a run from before they were
    recorded). An entry without a usable formed_s, centroid_m, area_m2 or pressure_pa is left out
    with a note; the figures number the others as in the file."""
    entries = summary.get("dry_spots")
    if entries is None:
        return []
    if not isinstance(entries, list):
        notes.append(f"{path}: dry_spots is not a list: dry spots left out of the figures")
        return []
    spots = []
    for k, entry in enumerate(entries):
        try:
            spots.append(_dry_spot(k + 1, entry))
        except (AttributeError, TypeError, ValueError, KeyError, IndexError):
            notes.append(f"{path}: dry_spots[{k}] is malformed: left out of the figures")
    return spots


def _dry_spot(number: int, entry: dict) -> DrySpot:
    def num(v) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError("not a finite number")
        return float(v)

    def history(key: str) -> np.ndarray:
        rows = entry.get(key) or []
        return np.array([[num(t), num(v)] for t, v in rows], dtype=float).reshape(-1, 2)

    cx, cy = entry["centroid_m"]
    filled = entry.get("filled_s")
    return DrySpot(number=number, formed=num(entry["formed_s"]), centroid=(num(cx), num(cy)),
                   area=num(entry["area_m2"]), pressure=num(entry["pressure_pa"]),
                   max_area=num(entry.get("max_area_m2", entry["area_m2"])),
                   filled=None if filled is None else num(filled),
                   area_history=history("area_history"),
                   pressure_history=history("pressure_history"))


def read_dry_spot_nodes(path: Path) -> DrySpotNodes:
    """dry_spots.csv: x_m, y_m and the spot's index (a whole number >= 0) per node."""
    _, cols = read_csv_columns(path)
    missing = [c for c in ("x_m", "y_m", "spot") if c not in cols]
    if missing:
        raise RunDataError(f"{path}: no column {', '.join(missing)}")
    x, y, spot = cols["x_m"], cols["y_m"], cols["spot"]
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise RunDataError(f"{path}: x_m and y_m must be finite")
    if not np.all((spot >= 0) & (spot == np.round(spot))):
        raise RunDataError(f"{path}: spot must be a whole number >= 0")
    return DrySpotNodes(x, y, spot.astype(int), path)


def _dry_spot_nodes_or_note(path: Path, spots: list[DrySpot],
                            notes: list[str]) -> DrySpotNodes | None:
    """dry_spots.csv if it is there and readable; else None, with a note where summary.json says
    some spot lasted to the end (and so the file should list its nodes)."""
    csv_path = path / "dry_spots.csv"
    if not csv_path.is_file():
        if any(s.filled is None for s in spots):
            notes.append(f"no dry_spots.csv in {path}: dry-spot outlines left out")
        return None
    try:
        return read_dry_spot_nodes(csv_path)
    except RunDataError as e:
        notes.append(f"{e}: dry-spot outlines left out")
        return None


def _sensors_path(path: Path) -> Path | None:
    """sensors.csv, else the sensors.csv.partial of a run that has not ended; None if neither."""
    for name in ("sensors.csv", "sensors.csv.partial"):
        if (path / name).is_file():
            return path / name
    return None


def read_geometry(path: Path) -> CaseGeometry:
    """geometry.json; a run directory without it was written by an lcmsph from before it."""
    if not path.is_file():
        raise RunDataError(f"{path.parent}: no geometry.json (written by an older lcmsph); run the "
                           "case again")
    try:
        return geometry_from_json(_read_json_object(path))
    except GeometryError as e:
        raise RunDataError(f"{path}: {e}") from None


def load_run(path: Path | str) -> RunData:
    """Read a run directory: timeseries.csv and geometry.json (required), summary.json,
    fill_time.csv, sensors.csv and dry_spots.csv (optional). Snapshots are listed and read on
    demand."""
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
    geometry = read_geometry(path / "geometry.json")
    summary_path = path / "summary.json"
    summary = {}
    if summary_path.is_file():
        summary = _read_json_object(summary_path)
    else:
        notes.append(f"no summary.json in {path} (run not finished?)")
    ft_path = path / "fill_time.csv"
    fill_time = read_fill_time(ft_path) if ft_path.is_file() else None
    sensor_path = _sensors_path(path)
    sensor_series = read_sensors(sensor_path, notes) if sensor_path else None
    dry_spots = read_dry_spots(summary, summary_path, notes)
    dry_spot_nodes = _dry_spot_nodes_or_note(path, dry_spots, notes)
    return RunData(path=path, name=path.resolve().name, series=series, columns=columns,
                   series_path=ts,
                   summary=summary, geometry=geometry, fill_time=fill_time,
                   sensor_series=sensor_series, sensor_path=sensor_path, dry_spots=dry_spots,
                   dry_spot_nodes=dry_spot_nodes, notes=notes)
