"""Reading lcmsph particle snapshots: VTK XML PolyData (.vtp) and the ParaView collection (.pvd).

lcmsph writes each DataArray inline with format="binary": one base64 stream holding the byte count
(header_type, UInt64) and then the raw little-endian values, uncompressed
(src/output/vtp_writer.cpp). format="ascii" arrays are read too. Compressed or appended data are
not: lcmsph does not write them.
"""

from __future__ import annotations

import base64
import binascii
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

# Particle kinds in the `kind` array.
RESIN, WALL, GATE_BUFFER = 0, 1, 2

_DTYPES = {
    "Float64": "f8", "Float32": "f4",
    "Int8": "i1", "Int16": "i2", "Int32": "i4", "Int64": "i8",
    "UInt8": "u1", "UInt16": "u2", "UInt32": "u4", "UInt64": "u8",
}


class VtpError(ValueError):
    """A snapshot file that cannot be read."""


@dataclass
class Snapshot:
    """One particle snapshot: `points` (n, 3) in m and the point arrays by name."""

    time: float
    points: np.ndarray
    arrays: dict[str, np.ndarray] = field(default_factory=dict)
    path: Path | None = None

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    @property
    def x(self) -> np.ndarray:
        return self.points[:, 0]

    @property
    def y(self) -> np.ndarray:
        return self.points[:, 1]

    @property
    def kind(self) -> np.ndarray:
        return self.arrays["kind"]

    def of_kind(self, kind: int) -> np.ndarray:
        """Boolean mask of the particles of one kind (RESIN, WALL, GATE_BUFFER)."""
        return self.kind == kind


def _decode(element: ET.Element, header_dtype: str, path: Path) -> np.ndarray:
    name = element.get("Name", "?")
    type_name = element.get("type")
    if type_name not in _DTYPES:
        raise VtpError(f"{path}: DataArray {name} has unsupported type {type_name!r}")
    dtype = np.dtype(_DTYPES[type_name]).newbyteorder("<")
    fmt = element.get("format", "ascii")
    text = element.text or ""
    if fmt == "ascii":
        values = np.array(text.split(), dtype=float).astype(dtype)
    elif fmt == "binary":
        try:
            raw = base64.b64decode("".join(text.split()), validate=True)
        except (binascii.Error, ValueError):
            raise VtpError(f"{path}: DataArray {name} is not valid base64") from None
        hsize = np.dtype(header_dtype).itemsize
        if len(raw) < hsize:
            raise VtpError(f"{path}: DataArray {name} is truncated")
        nbytes = int(np.frombuffer(raw[:hsize], dtype=header_dtype)[0])
        if nbytes > len(raw) - hsize or nbytes % dtype.itemsize:
            raise VtpError(f"{path}: DataArray {name} holds {len(raw) - hsize} bytes, "
                           f"header says {nbytes}")
        values = np.frombuffer(raw[hsize:hsize + nbytes], dtype=dtype)
    else:
        raise VtpError(f"{path}: DataArray {name} has format={fmt!r} (only binary and ascii)")
    components = int(element.get("NumberOfComponents", "1"))
    if components > 1:
        if values.size % components:
            raise VtpError(f"{path}: DataArray {name} length is not a multiple of "
                           f"{components} components")
        values = values.reshape(-1, components)
    return values.astype(dtype.newbyteorder("="))


def read_vtp(path: Path | str, time: float | None = None) -> Snapshot:
    """Read one .vtp snapshot. Raises OSError if unreadable, VtpError if malformed."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise VtpError(f"{path}: not valid XML ({e})") from None
    if root.get("type") != "PolyData":
        raise VtpError(f"{path}: not a VTK PolyData file")
    if root.get("compressor"):
        raise VtpError(f"{path}: compressed data ({root.get('compressor')}) is not supported")
    if root.get("byte_order", "LittleEndian") != "LittleEndian":
        raise VtpError(f"{path}: only LittleEndian files are supported")
    header = {"UInt64": "<u8", "UInt32": "<u4"}.get(root.get("header_type", "UInt32"))
    if header is None:
        raise VtpError(f"{path}: unsupported header_type {root.get('header_type')!r}")
    piece = root.find("PolyData/Piece")
    if piece is None:
        raise VtpError(f"{path}: no PolyData Piece")
    n = int(piece.get("NumberOfPoints", "0"))
    points_el = piece.find("Points/DataArray")
    if points_el is None:
        raise VtpError(f"{path}: no Points")
    points = _decode(points_el, header, path).astype(float).reshape(-1, 3)
    if len(points) != n:
        raise VtpError(f"{path}: {len(points)} points, NumberOfPoints says {n}")
    arrays = {}
    for el in piece.findall("PointData/DataArray"):
        values = _decode(el, header, path)
        if len(values) != n:
            raise VtpError(f"{path}: DataArray {el.get('Name')} has {len(values)} tuples, "
                           f"expected {n}")
        arrays[el.get("Name")] = values
    if time is None:
        tv = root.find("PolyData/FieldData/DataArray[@Name='TimeValue']")
        time = float(_decode(tv, header, path)[0]) if tv is not None else float("nan")
    if "kind" not in arrays:
        raise VtpError(f"{path}: no 'kind' point array")
    return Snapshot(time, points, arrays, path)


def read_pvd(path: Path | str) -> list[tuple[float, Path]]:
    """The (time, file) frames of a .pvd collection, in time order; files relative to the .pvd's
    folder are made absolute. Raises OSError if unreadable, VtpError if malformed."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise VtpError(f"{path}: not valid XML ({e})") from None
    frames = []
    for ds in root.iter("DataSet"):
        try:
            t = float(ds.get("timestep", "nan"))
        except ValueError:
            raise VtpError(f"{path}: DataSet timestep {ds.get('timestep')!r} is not a number")
        file = ds.get("file")
        if not file:
            raise VtpError(f"{path}: DataSet without a file")
        frames.append((t, (path.parent / file)))
    frames.sort(key=lambda f: f[0])
    return frames
