"""manifest.json: for each figure written, what was drawn on it, so that a test can hold every
figure against the run's data files. The entries are taken from the arrays handed to matplotlib
(after any filtering), not recomputed beside them: `plot_series` draws a line and records it,
`plot_marker` a point.

    {"format": "lcmsph-figures", "version": 1,
     "run": RUN_DIR,                               # `plot`; `compare` has "runs": [{label, path}]
     "figures": {NAME.png: {...}, ...}}

A figure's entry holds what applies of:
    "series":  [{"name", "run" (compare only), "points", "x_range", "y_range",
                 "source": {"file", "x", "y", "y_scale"} or null}, ...]
               one per line drawn, in drawing order; points: samples handed to matplotlib (nan
               included); ranges: [min, max] of the finite values drawn, in the axes' units (null
               if none); source: the data file and columns the line was drawn from, the y values
               being y_scale times the column (null for a computed line)
    "markers": [{"name", "x", "y"}, ...]            points and vertical lines (y null) drawn
    "panels":  [{"time_s", "file", ...}, ...]       snapshot panels, file relative to the run
    "legend":  [label, ...]                         the legend's entries (the fill-time map)
and the figure's own numbers (the fill-time map's node counts, the compared fronts, ...).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

MANIFEST_FORMAT, MANIFEST_VERSION = "lcmsph-figures", 1
MANIFEST = "manifest.json"


def value_range(values) -> list[float] | None:
    """[min, max] of the finite values, None if there are none."""
    v = np.asarray(values, dtype=float).ravel()
    v = v[np.isfinite(v)]
    return [float(v.min()), float(v.max())] if v.size else None


def drawn_from(file: str, y: str, y_scale: float = 1.0, x: str = "time_s") -> dict:
    """A line's source: the columns x and y of a data file, y drawn as y_scale * y."""
    return {"file": file, "x": x, "y": y, "y_scale": y_scale}


def plot_series(ax, record: dict, name: str, x, y, source: dict | None = None,
                run: str | None = None, **style):
    """ax.plot(x, y, **style), and the line's entry in record["series"]."""
    entry = {"name": name} | ({"run": run} if run is not None else {})
    entry |= {"points": int(np.size(y)), "x_range": value_range(x), "y_range": value_range(y),
              "source": source}
    record.setdefault("series", []).append(entry)
    return ax.plot(x, y, **style)


def add_marker(record: dict, name: str, x: float, y: float | None = None,
               details: dict | None = None) -> None:
    """A marker's entry in record["markers"]: a point, or (y None) a vertical line at x; details:
    what else identifies it (the sensor, the fraction)."""
    record.setdefault("markers", []).append({"name": name, **(details or {}), "x": x, "y": y})


def plot_marker(ax, record: dict, name: str, x: float, y: float, details: dict | None = None,
                **style):
    """ax.plot([x], [y], **style), and the point's entry in record["markers"]."""
    add_marker(record, name, x, y, details)
    return ax.plot([x], [y], **style)


def jsonable(value):
    """value with numpy types as Python ones and non-finite numbers as null (JSON has no nan)."""
    if isinstance(value, dict):
        return {k: jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    return value


def write_json(path: Path, data) -> Path:
    """Write data as JSON atomically: to a temporary file beside path, then renamed over it."""
    text = json.dumps(jsonable(data), indent=2, allow_nan=False) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        temporary.write_text(text)
        os.replace(temporary, path)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
    return path


def write_manifest(fig_dir: Path, figures: dict, **runs) -> Path:
    """fig_dir/manifest.json for the figures written (name: entry); runs: run= or runs=."""
    return write_json(fig_dir / MANIFEST, {"format": MANIFEST_FORMAT, "version": MANIFEST_VERSION,
                                           **runs, "figures": figures})
