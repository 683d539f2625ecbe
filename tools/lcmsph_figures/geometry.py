"""The mold of a case as plain geometry: the outline, the holes, the gates and the vents.

Built from the `[mold]`, `[[gate]]` and `[[vent]]` tables of a run's case.toml (all lengths in
metres). Used for drawing and for the directions and distances the comparison figures need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from matplotlib.path import Path as MplPath


class CaseGeometryError(ValueError):
    """The case's mold, gates or vents are not laid out as expected."""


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
class Mold:
    outline: np.ndarray  # (n, 2) m, not closed
    holes: list[Hole] = field(default_factory=list)
    gates: list[Opening] = field(default_factory=list)
    vents: list[Opening] = field(default_factory=list)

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
                _openings(case.get("vent"), "vent"))
