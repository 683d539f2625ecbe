"""The mold of a run as plain geometry: the outline, the holes, the gates, the vents, the
preform zones and the sensors; and the numbers of the case the figures and the reproduction checks
use (spacing, fill threshold, resin, bulk preform).

Built from the run's geometry.json, which `lcmsph run` writes beside case.toml: the case as the run
resolved it, in SI units (all lengths in metres). The case file itself is read by lcmsph only.
Used for drawing and for the directions and distances the comparison figures need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from matplotlib.path import Path as MplPath


GEOMETRY_FORMAT, GEOMETRY_VERSION = "lcmsph-geometry", 1


class GeometryError(ValueError):
    """geometry.json is not laid out as expected."""


@dataclass
class Preform:
    """The fibre preform's numbers, of the bulk or of a zone (as the run resolved them)."""

    porosity: float
    permeability: float  # K1, m^2
    permeability_2: float  # K2, m^2
    angle: float  # direction of K1, degrees counter-clockwise from x
    forchheimer: float

    @property
    def anisotropic(self) -> bool:
        return self.permeability_2 != self.permeability


@dataclass
class Resin:
    viscosity: float  # Pa s
    density: float  # kg/m^3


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
    label: str = ""  # its preform numbers that differ from the bulk's, e.g. "eps 0.4, K 2e-10 m²"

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


# ---- building from geometry.json -----------------------------------------------------------------

@dataclass
class CaseGeometry:
    """geometry.json: the mold and the case's numbers, as the run resolved them."""

    mold: Mold
    spacing: float  # m, the particle spacing dx
    fill_threshold: float  # filled fraction at which the run counts the mold as filled
    resin: Resin
    preform: Preform  # the bulk's; a zone's own are in its label where they differ


def geometry_from_json(data) -> CaseGeometry:
    """The CaseGeometry of a parsed geometry.json (lcmsph's own file, of a case it has checked).
    Raises GeometryError, in one line, for another format or version or a file not laid out as
    version 1 is."""
    if not isinstance(data, dict) or data.get("format") != GEOMETRY_FORMAT:
        raise GeometryError(f"not an {GEOMETRY_FORMAT} file (no \"format\": \"{GEOMETRY_FORMAT}\")")
    if data.get("version") != GEOMETRY_VERSION:
        raise GeometryError(f"version {data.get('version')!r}; this tool reads version "
                            f"{GEOMETRY_VERSION}")
    try:
        bulk = _preform(data["preform"])
        holes = [_hole(h) for h in data["holes"]]
        mold = Mold(outline=_points(data["outline"]), holes=holes,
                    gates=[_gate(g, holes) for g in data["gates"]],
                    vents=[Opening(v["name"], _points(v["from"]), _points(v["to"])) for v in data["vents"]],
                    zones=[Zone(z["name"], _points(z["points"]), [_points(h) for h in z["holes"]],
                                preform_label(_preform(z), bulk)) for z in data["zones"]],
                    sensors=[Sensor(s["name"], _points(s["at"])) for s in data["sensors"]])
        return CaseGeometry(mold=mold, spacing=float(data["spacing_m"]),
                            fill_threshold=float(data["fill_threshold"]),
                            resin=Resin(float(data["resin"]["viscosity_Pa_s"]),
                                        float(data["resin"]["density_kg_m3"])),
                            preform=bulk)
    except (KeyError, IndexError, TypeError, ValueError) as e:
        raise GeometryError(f"not laid out as version {GEOMETRY_VERSION} is ({type(e).__name__}: {e})") from None


def preform_label(zone: Preform, bulk: Preform) -> str:
    """The zone's preform numbers that differ from the bulk's, as a short text ("" when none do):
    its porosity, its permeability (K, or K1, K2 and the angle of K1 where it is anisotropic) and
    its Forchheimer coefficient."""
    parts = []
    if zone.porosity != bulk.porosity:
        parts.append(f"eps {_number_text(zone.porosity)}")
    if (zone.permeability, zone.permeability_2, zone.angle) != (bulk.permeability,
                                                                 bulk.permeability_2, bulk.angle):
        if zone.anisotropic:
            parts.append(f"K1 {_number_text(zone.permeability)}, K2 "
                         f"{_number_text(zone.permeability_2)} m² at {_number_text(zone.angle)}°")
        else:
            parts.append(f"K {_number_text(zone.permeability)} m²")
    if zone.forchheimer != bulk.forchheimer:
        parts.append(f"Forchheimer {_number_text(zone.forchheimer)}")
    return ", ".join(parts)


def _number_text(value: float) -> str:
    """3 significant digits, exponents without padding: 2e-10, 0.45, 1.5e+03 -> 1.5e3."""
    text = f"{value:.3g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def _points(value) -> np.ndarray:
    """A point [x, y] or a list of points [[x, y], ...] as a float array."""
    return np.asarray(value, dtype=float)


def _preform(table: dict) -> Preform:
    return Preform(*(float(table[key]) for key in
                     ("porosity", "permeability_m2", "permeability_2_m2", "angle_deg", "forchheimer")))


def _hole(table: dict) -> Hole:
    if table["kind"] == "circle":
        return Hole(centre=_points(table["centre"]), radius=float(table["radius"]))
    return Hole(points=_points(table["points"]))


def _gate(table: dict, holes: list[Hole]) -> Opening:
    """A gate: a segment of the outline, or (with "hole") the boundary of that circle hole. Its
    velocity is the constant infusion velocity (None for a pressure gate or a ramp)."""
    velocity = None if table["velocity_m_s"] is None else float(table["velocity_m_s"])
    if table["hole"] is None:
        return Opening(table["name"], _points(table["from"]), _points(table["to"]), velocity)
    ring = holes[table["hole"]].boundary()
    return Opening(table["name"], ring[0], ring[0], velocity, ring)
