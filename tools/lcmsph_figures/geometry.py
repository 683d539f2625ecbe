"""The mold of a case as plain geometry: the outline, the holes, the gates, the vents, the
preform zones and the sensors.

Built from the `[mold]`, `[[gate]]`, `[[vent]]`, `[[zone]]` and `[[sensor]]` tables of a run's
case.toml (all lengths in metres). Used for drawing and for the directions and distances the
comparison figures need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from matplotlib.path import Path as MplPath


class CaseGeometryError(ValueError):
    """The case's mold, gates, vents, zones or sensors are not laid out as expected."""


@dataclass
class Opening:
    """A gate or a vent: a straight segment on the outline, or (gates) the boundary of a circle hole,
    then `ring` holds that boundary as a closed polyline and start = end is a point on it."""

    name: str
    start: np.ndarray  # (2,) m
    end: np.ndarray  # (2,) m
    velocity: float | None = None  # m/s, gates with a constant infusion velocity only
    ring: np.ndarray | None = None  # (n, 2) m, closed, for a gate round a hole

    @property
    def length(self) -> float:
        if self.ring is not None:
            return float(np.sum(np.hypot(*np.diff(self.ring, axis=0).T)))
        return float(np.hypot(*(self.end - self.start)))

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (self.start + self.end)

    @property
    def tangent(self) -> np.ndarray:
        d = self.end - self.start
        return d / np.hypot(*d)


@dataclass
class Hole:
    """A hole in the preform: a polygon, or a circle (centre and radius)."""

    points: np.ndarray | None = None  # (n, 2) m, polygon holes
    centre: np.ndarray | None = None  # (2,) m, circular holes
    radius: float | None = None

    @property
    def is_circle(self) -> bool:
        return self.centre is not None

    def boundary(self, segments: int = 180) -> np.ndarray:
        """Closed boundary polyline (first point repeated at the end), m."""
        if self.is_circle:
            a = np.linspace(0.0, 2.0 * math.pi, segments + 1)
            return np.column_stack([self.centre[0] + self.radius * np.cos(a),
                                    self.centre[1] + self.radius * np.sin(a)])
        return np.vstack([self.points, self.points[:1]])

    def area(self) -> float:
        if self.is_circle:
            return math.pi * self.radius ** 2
        return abs(polygon_area(self.points))

    def contains(self, xy: np.ndarray) -> np.ndarray:
        xy = np.atleast_2d(xy)
        if self.is_circle:
            return np.hypot(xy[:, 0] - self.centre[0], xy[:, 1] - self.centre[1]) < self.radius
        return MplPath(self.points).contains_points(xy)


@dataclass
class Zone:
    """A preform zone: a polygon (it may reach past the mold) less its holes, with its own preform
    numbers; where zones overlap the later one wins."""

    name: str
    points: np.ndarray  # (n, 2) m, not closed
    holes: list[np.ndarray] = field(default_factory=list)  # (n, 2) m each, not closed
    label: str = ""  # the preform numbers it sets, e.g. "eps 0.4, K 2e-10 m²"

    def boundaries(self) -> list[np.ndarray]:
        """Closed polylines of the outline and of each hole, m."""
        return [np.vstack([p, p[:1]]) for p in [self.points] + self.holes]

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """True for the points inside the polygon and outside its holes."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        inside = MplPath(self.points).contains_points(xy)
        for hole in self.holes:
            inside &= ~MplPath(hole).contains_points(xy)
        return inside


@dataclass
class Sensor:
    """A named point of the cavity where the run records pressure and first wetting."""

    name: str
    at: np.ndarray  # (2,) m


@dataclass
class Mold:
    outline: np.ndarray  # (n, 2) m, not closed
    holes: list[Hole] = field(default_factory=list)
    gates: list[Opening] = field(default_factory=list)
    vents: list[Opening] = field(default_factory=list)
    zones: list[Zone] = field(default_factory=list)
    sensors: list[Sensor] = field(default_factory=list)

    def closed_outline(self) -> np.ndarray:
        return np.vstack([self.outline, self.outline[:1]])

    def bbox(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax), m."""
        return (float(self.outline[:, 0].min()), float(self.outline[:, 0].max()),
                float(self.outline[:, 1].min()), float(self.outline[:, 1].max()))

    def size(self) -> float:
        xmin, xmax, ymin, ymax = self.bbox()
        return max(xmax - xmin, ymax - ymin)

    def cavity_area(self) -> float:
        return abs(polygon_area(self.outline)) - sum(h.area() for h in self.holes)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """True for the points inside the outline and outside every hole."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        inside = MplPath(self.outline).contains_points(xy)
        for hole in self.holes:
            inside &= ~hole.contains(xy)
        return inside

    def zone_anchor(self, zone: Zone, samples: int = 200) -> np.ndarray | None:
        """A point for the zone's name: the centroid of the part of the zone inside the mold, or,
        where that falls outside the part or near its edge (a bent zone, one with a hole), the
        point of the part nearest to it among those at least half the part's greatest depth from
        its edge. None when the zone does not reach into the mold. Sampled on a grid of square
        cells."""
        xmin, xmax, ymin, ymax = self.bbox()
        lo = np.maximum(zone.points.min(axis=0), [xmin, ymin])
        hi = np.minimum(zone.points.max(axis=0), [xmax, ymax])
        if np.any(hi <= lo):
            return None
        h = float(np.max(hi - lo)) / samples
        n = np.maximum(np.ceil((hi - lo) / h).astype(int), 1)
        gx, gy = np.meshgrid(lo[0] + (np.arange(n[0]) + 0.5) * (hi[0] - lo[0]) / n[0],
                             lo[1] + (np.arange(n[1]) + 0.5) * (hi[1] - lo[1]) / n[1])
        xy = np.column_stack([gx.ravel(), gy.ravel()])
        part = (zone.contains(xy) & self.contains(xy)).reshape(gx.shape)
        if not part.any():
            return None
        c = xy[part.ravel()].mean(axis=0)
        depth = _grid_depth(part)
        deep = (depth >= 0.5 * depth.max()).ravel()
        if deep[np.argmin(np.hypot(*(xy - c).T))] and zone.contains(c)[0] and self.contains(c)[0]:
            return c
        candidates = xy[deep]
        return candidates[np.argmin(np.hypot(*(candidates - c).T))]

    def inward_normal(self, opening: Opening) -> np.ndarray:
        """Unit normal of the opening's segment that points into the outline polygon."""
        t = opening.tangent
        n = np.array([-t[1], t[0]])
        probe = opening.centre + 1e-3 * opening.length * n
        if MplPath(self.outline).contains_point(tuple(probe)):
            return n
        return -n

    def ray_distance(self, origin: np.ndarray, direction: np.ndarray) -> float:
        """Distance from origin along the unit direction to the first wall (outline or hole)
        beyond a small offset; inf if none is hit."""
        eps = 1e-6 * self.size()
        best = math.inf
        for poly in [self.outline] + [h.points for h in self.holes if not h.is_circle]:
            for s in _ray_polygon_hits(origin, direction, poly):
                if s > eps:
                    best = min(best, s)
        for h in self.holes:
            if h.is_circle:
                for s in _ray_circle_hits(origin, direction, h.centre, h.radius):
                    if s > eps:
                        best = min(best, s)
        return best

    def same_layout(self, other: "Mold", tol: float = 1e-9) -> bool:
        """True when the outline and the holes are the same (to tol, m)."""
        def same(a, b):
            return a.shape == b.shape and bool(np.all(np.abs(a - b) <= tol))
        if not same(self.outline, other.outline) or len(self.holes) != len(other.holes):
            return False
        return all(same(a.boundary(), b.boundary()) for a, b in zip(self.holes, other.holes))


def polygon_area(points: np.ndarray) -> float:
    """Signed area (shoelace), positive for counter-clockwise points."""
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _grid_depth(mask: np.ndarray) -> np.ndarray:
    """For each True cell of a boolean grid, how many 4-neighbour erosions it survives plus one
    (cells beyond the grid count as False); 0 for False cells."""
    depth = np.zeros(mask.shape, dtype=int)
    current = mask.copy()
    while current.any():
        depth += current
        padded = np.pad(current, 1, constant_values=False)
        current = (current & padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2]
                   & padded[1:-1, 2:])
    return depth


def _ray_polygon_hits(origin, direction, poly):
    a = poly
    b = np.roll(poly, -1, axis=0)
    e = b - a
    # Solve origin + s d = a + r e for s, r.
    denom = direction[0] * (-e[:, 1]) - direction[1] * (-e[:, 0])
    ok = np.abs(denom) > 1e-300
    w = a - origin
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (w[:, 0] * (-e[:, 1]) - w[:, 1] * (-e[:, 0])) / denom
        r = (direction[0] * w[:, 1] - direction[1] * w[:, 0]) / denom
    hit = ok & (r >= 0.0) & (r <= 1.0)
    return s[hit].tolist()


def _ray_circle_hits(origin, direction, centre, radius):
    w = origin - centre
    b = float(np.dot(w, direction))
    c = float(np.dot(w, w)) - radius ** 2
    disc = b * b - c
    if disc < 0.0:
        return []
    root = math.sqrt(disc)
    return [-b - root, -b + root]


# ---- building from the case dict -----------------------------------------------------------------

def _point(value, what: str) -> np.ndarray:
    try:
        p = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise CaseGeometryError(f"{what} is not a point [x, y]") from None
    if p.shape != (2,):
        raise CaseGeometryError(f"{what} is not a point [x, y]")
    return p


def _points(value, what: str, minimum: int) -> np.ndarray:
    try:
        p = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise CaseGeometryError(f"{what} is not a list of points [[x, y], ...]") from None
    if p.ndim != 2 or p.shape[1] != 2 or p.shape[0] < minimum:
        raise CaseGeometryError(f"{what} is not a list of at least {minimum} points [[x, y], ...]")
    return p


def _openings(tables, section: str, named_holes: dict | None = None) -> list[Opening]:
    if tables is None:
        return []
    if not isinstance(tables, list):
        raise CaseGeometryError(f"[[{section}]] is not an array of tables")
    result = []
    for i, t in enumerate(tables):
        if not isinstance(t, dict):
            raise CaseGeometryError(f"[[{section}]] entry {i + 1} is not a table")
        name = str(t.get("name", f"{section}{i + 1}"))
        velocity = t.get("velocity")
        velocity = float(velocity) if isinstance(velocity, (int, float)) else None
        if "hole" in t and named_holes is not None:
            hole = named_holes.get(str(t["hole"]))
            if hole is None:
                raise CaseGeometryError(f"{section} '{name}' runs round no named circle hole")
            ring = hole.boundary()
            result.append(Opening(name, ring[0], ring[0], velocity, ring))
            continue
        result.append(Opening(name, _point(t.get("from"), f"{section} '{name}' from"),
                              _point(t.get("to"), f"{section} '{name}' to"), velocity))
    return result


def _number_text(value: float) -> str:
    """3 significant digits, exponents without padding: 2e-10, 0.45, 1.5e+03 -> 1.5e3."""
    text = f"{value:.3g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def _zone_label(t: dict, name: str) -> str:
    """The preform numbers a [[zone]] table sets, as a short text ("" when it sets none)."""
    numbers = {}
    for key in ("porosity", "permeability", "permeability_2", "angle", "forchheimer"):
        if key in t:
            value = t[key]
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise CaseGeometryError(f"zone '{name}' {key} is not a number")
            numbers[key] = float(value)
    parts = []
    if "porosity" in numbers:
        parts.append(f"eps {_number_text(numbers['porosity'])}")
    if "permeability_2" in numbers:
        k1 = _number_text(numbers["permeability"]) if "permeability" in numbers else "?"
        angle = f" at {_number_text(numbers['angle'])}°" if "angle" in numbers else ""
        parts.append(f"K1 {k1}, K2 {_number_text(numbers['permeability_2'])} m²{angle}")
    elif "permeability" in numbers:
        parts.append(f"K {_number_text(numbers['permeability'])} m²")
    if "forchheimer" in numbers:
        parts.append(f"Forchheimer {_number_text(numbers['forchheimer'])}")
    return ", ".join(parts)


def _zones(tables) -> list[Zone]:
    """The [[zone]] tables (each with optional [[zone.hole]] tables) as Zones, in case order."""
    if tables is None:
        return []
    if isinstance(tables, dict):
        tables = [tables]
    if not isinstance(tables, list):
        raise CaseGeometryError("[[zone]] is not an array of tables")
    result = []
    for i, t in enumerate(tables):
        if not isinstance(t, dict):
            raise CaseGeometryError(f"[[zone]] entry {i + 1} is not a table")
        name = str(t.get("name", f"zone{i + 1}"))
        if "points" not in t:
            raise CaseGeometryError(f"zone '{name}' has no points")
        points = _points(t["points"], f"zone '{name}' points", 3)
        raw_holes = t.get("hole", [])
        if isinstance(raw_holes, dict):
            raw_holes = [raw_holes]
        if not isinstance(raw_holes, list):
            raise CaseGeometryError(f"zone '{name}' hole is not an array of tables")
        holes = []
        for k, h in enumerate(raw_holes):
            if not isinstance(h, dict):
                raise CaseGeometryError(f"zone '{name}' hole entry {k + 1} is not a table")
            holes.append(_points(h.get("points"), f"zone '{name}' hole {k + 1} points", 3))
        result.append(Zone(name, points, holes, _zone_label(t, name)))
    return result


def _sensors(tables) -> list[Sensor]:
    """The [[sensor]] tables as Sensors, in case order."""
    if tables is None:
        return []
    if isinstance(tables, dict):
        tables = [tables]
    if not isinstance(tables, list):
        raise CaseGeometryError("[[sensor]] is not an array of tables")
    result = []
    for i, t in enumerate(tables):
        if not isinstance(t, dict):
            raise CaseGeometryError(f"[[sensor]] entry {i + 1} is not a table")
        name = str(t.get("name", f"sensor{i + 1}"))
        if "at" not in t:
            raise CaseGeometryError(f"sensor '{name}' has no point at = [x, y]")
        result.append(Sensor(name, _point(t["at"], f"sensor '{name}' at")))
    return result


def mold_from_case(case: dict) -> Mold:
    """The Mold of a parsed case.toml. Raises CaseGeometryError on a malformed layout."""
    mold = case.get("mold")
    if not isinstance(mold, dict) or "outline" not in mold:
        raise CaseGeometryError("no [mold] outline")
    outline = _points(mold["outline"], "mold.outline", 3)
    holes = []
    named_holes = {}
    raw_holes = mold.get("hole", [])
    if isinstance(raw_holes, dict):
        raw_holes = [raw_holes]
    for i, h in enumerate(raw_holes or []):
        if not isinstance(h, dict):
            raise CaseGeometryError(f"mold.hole entry {i + 1} is not a table")
        centre = h.get("centre", h.get("center"))
        if centre is not None:
            radius = h.get("radius")
            if not isinstance(radius, (int, float)) or radius <= 0:
                raise CaseGeometryError(f"mold.hole entry {i + 1} has no positive radius")
            holes.append(Hole(centre=_point(centre, f"mold.hole {i + 1} centre"),
                              radius=float(radius)))
            if "name" in h:
                named_holes[str(h["name"])] = holes[-1]
        else:
            holes.append(Hole(points=_points(h.get("points"), f"mold.hole {i + 1} points", 3)))
    return Mold(outline, holes, _openings(case.get("gate"), "gate", named_holes),
                _openings(case.get("vent"), "vent"), _zones(case.get("zone")),
                _sensors(case.get("sensor")))
