"""The fill-time map on its lattice, and the front measurements taken from it.

fill_time.csv holds one row per lattice node inside the cavity. `lattice_map` puts the nodes back
on their (ny, nx) grid, so that holes and notches stay out of the map (no node there) and
matplotlib can draw and contour it directly. The front at time t* is the iso-line fill_time = t*.

Front measurements use a gate's frame: u along the gate (0 at its centre), s the depth along the
gate's inward normal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .geometry import Mold, Opening


@dataclass
class LatticeMap:
    x0: float  # m, x of node column 0
    y0: float  # m, y of node row 0
    dx: float  # m
    t: np.ndarray  # (ny, nx) s; nan where no node or never wetted
    node: np.ndarray  # (ny, nx) bool: a cavity node is there

    @property
    def wetted(self) -> np.ndarray:
        return self.node & np.isfinite(self.t)

    @property
    def dry(self) -> np.ndarray:
        return self.node & ~np.isfinite(self.t)

    def with_dry_as(self, t_dry: float) -> "LatticeMap":
        """A copy in which never-wetted nodes hold t_dry (a time after the run's end), so that
        contours and front crossings next to the dry region are not cut off."""
        t = self.t.copy()
        t[self.dry] = t_dry
        return LatticeMap(self.x0, self.y0, self.dx, t, self.node.copy())

    @property
    def xc(self) -> np.ndarray:
        return self.x0 + self.dx * np.arange(self.t.shape[1])

    @property
    def yc(self) -> np.ndarray:
        return self.y0 + self.dx * np.arange(self.t.shape[0])

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """Cell edges (node +- dx/2) in x and y, for pcolormesh."""
        nx, ny = self.t.shape[1], self.t.shape[0]
        return (self.x0 + self.dx * (np.arange(nx + 1) - 0.5),
                self.y0 + self.dx * (np.arange(ny + 1) - 0.5))

    def mask_of(self, px, py) -> np.ndarray:
        """(ny, nx) bool: True at the nodes of this map at the points (px, py), such as the
        nodes of one dry spot in dry_spots.csv. Raises NotALatticeError if a point is not one of
        the map's nodes, so that an outline is never drawn on a lattice it does not belong to."""
        fi = (np.asarray(px, dtype=float) - self.x0) / self.dx
        fj = (np.asarray(py, dtype=float) - self.y0) / self.dx
        i, j = np.rint(fi).astype(int), np.rint(fj).astype(int)
        ny, nx = self.node.shape
        off = ((np.abs(fi - i) > 0.05) | (np.abs(fj - j) > 0.05) | (i < 0) | (i >= nx) | (j < 0)
               | (j >= ny))
        if off.any() or not self.node[j, i].all():
            raise NotALatticeError("the nodes are not nodes of fill_time.csv's lattice")
        mask = np.zeros(self.node.shape, dtype=bool)
        mask[j, i] = True
        return mask

    def unwetted_at(self, t: float) -> np.ndarray:
        """(ny, nx) bool: the cavity nodes not yet wetted at time t (fill time > t, or never)."""
        with np.errstate(invalid="ignore"):
            return self.node & ~(self.t <= t)

    def sample(self, px, py, min_weight: float = 0.24) -> np.ndarray:
        """Fill time at points, bilinear over the surrounding nodes that hold a value, with the
        weights of the others (no node, never wetted) left out and the rest renormalised; nan
        where those weights sum to less than min_weight. The default reaches half a spacing
        past the last node row (the wall band) but not across holes; min_weight=1 asks for
        four nodes."""
        px = np.atleast_1d(np.asarray(px, dtype=float))
        py = np.atleast_1d(np.asarray(py, dtype=float))
        ny, nx = self.t.shape
        fx = (px - self.x0) / self.dx
        fy = (py - self.y0) / self.dx
        i0 = np.floor(fx).astype(int)
        j0 = np.floor(fy).astype(int)
        ax, ay = fx - i0, fy - j0
        acc = np.zeros(px.shape)
        wsum = np.zeros(px.shape)
        for di, dj, w in ((0, 0, (1 - ax) * (1 - ay)), (1, 0, ax * (1 - ay)),
                          (0, 1, (1 - ax) * ay), (1, 1, ax * ay)):
            i, j = i0 + di, j0 + dj
            inb = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
            v = np.full(px.shape, np.nan)
            v[inb] = self.t[j[inb], i[inb]]
            ok = np.isfinite(v)
            acc[ok] += w[ok] * v[ok]
            wsum[ok] += w[ok]
        out = np.full(px.shape, np.nan)
        good = wsum >= min_weight * (1 - 1e-9)
        out[good] = acc[good] / wsum[good]
        return out


def grow_within(seed: np.ndarray, region: np.ndarray) -> np.ndarray:
    """The nodes of `region` (a bool grid) joined to `seed` through side neighbours, as the
    simulator joins the nodes of a dry spot; by repeated one-node dilation, which takes as many
    steps as the component is long and needs no image library."""
    comp = seed & region
    while True:
        grown = comp.copy()
        grown[1:, :] |= comp[:-1, :]
        grown[:-1, :] |= comp[1:, :]
        grown[:, 1:] |= comp[:, :-1]
        grown[:, :-1] |= comp[:, 1:]
        grown &= region
        if np.array_equal(grown, comp):
            return comp
        comp = grown


class NotALatticeError(ValueError):
    pass


def dry_time(lmap: LatticeMap, final_time: float | None) -> float:
    """A fill time for the never-wetted nodes: the run's final time, or the latest wetting."""
    wet = lmap.t[lmap.wetted]
    latest = float(wet.max()) if wet.size else 0.0
    if final_time is not None and math.isfinite(final_time):
        return max(latest, float(final_time))
    return latest


def lattice_map(x, y, t, spacing: float | None = None) -> LatticeMap:
    """Grid node values (x, y, t) on their square lattice. spacing: dx if known (else inferred
    from the node coordinates). Raises NotALatticeError if the nodes are not on one lattice."""
    x, y, t = (np.asarray(a, dtype=float) for a in (x, y, t))
    if x.size == 0:
        raise NotALatticeError("no nodes")
    if spacing is None or not spacing > 0:
        return _grid(x, y, t, _inferred_spacing(x, y))
    try:
        return _grid(x, y, t, float(spacing))
    except NotALatticeError as first:
        try:  # the nodes may be on a finer or coarser lattice than the particles
            return _grid(x, y, t, _inferred_spacing(x, y))
        except NotALatticeError:
            raise first from None


def _inferred_spacing(x, y) -> float:
    steps = np.concatenate([np.diff(np.unique(v)) for v in (x, y)])
    steps = steps[steps > 1e-9 * max(float(np.ptp(x)), float(np.ptp(y)))]
    if steps.size == 0:
        raise NotALatticeError("cannot infer the node spacing")
    return float(steps.min())


def _grid(x, y, t, dx: float) -> LatticeMap:
    x0, y0 = float(x.min()), float(y.min())
    fi, fj = (x - x0) / dx, (y - y0) / dx
    i, j = np.rint(fi).astype(int), np.rint(fj).astype(int)
    if np.max(np.abs(fi - i), initial=0) > 0.05 or np.max(np.abs(fj - j), initial=0) > 0.05:
        raise NotALatticeError(f"the nodes are not on a square lattice of spacing {dx:g} m")
    nx, ny = int(i.max()) + 1, int(j.max()) + 1
    if nx * ny > 50_000_000:
        raise NotALatticeError("lattice too large")
    if np.unique(j.astype(np.int64) * nx + i).size != i.size:
        raise NotALatticeError(f"two nodes share a lattice point of spacing {dx:g} m")
    grid = np.full((ny, nx), np.nan)
    node = np.zeros((ny, nx), dtype=bool)
    grid[j, i] = t
    node[j, i] = True
    return LatticeMap(x0, y0, dx, grid, node)


# ---- measurements in a gate's frame -------------------------------------------------------------

def gate_frame(mold: Mold, gate: Opening) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(centre, tangent, inward normal, distance from the centre to the opposite wall along the
    normal), m."""
    n = mold.inward_normal(gate)
    return gate.centre, gate.tangent, n, mold.ray_distance(gate.centre, n)


def line_fill_time(lmap: LatticeMap, origin, direction, length: float, step: float | None = None,
                   min_weight: float = 0.24):
    """(s, t): fill time sampled from origin along direction, for s in [0, length]."""
    step = step or lmap.dx / 4.0
    s = np.arange(0.0, length + 0.5 * step, step)
    return s, lmap.sample(origin[0] + s * direction[0], origin[1] + s * direction[1], min_weight)


def reached_depth(s: np.ndarray, t: np.ndarray) -> float:
    """Largest s up to which the samples are wetted without a gap, counting from the first wetted
    one (0 if none is)."""
    ok = np.isfinite(t)
    if not ok.any():
        return 0.0
    first = int(np.argmax(ok))
    gap = np.nonzero(~ok[first:])[0]
    last = first + (gap[0] - 1 if gap.size else ok[first:].size - 1)
    return float(s[last])


def time_at_depth(lmap: LatticeMap, mold: Mold, gate: Opening, depth: float) -> float:
    """Fill time at `depth` along the gate's centre line (nan if that point is dry)."""
    c, _, n, _ = gate_frame(mold, gate)
    return float(lmap.sample([c[0] + depth * n[0]], [c[1] + depth * n[1]])[0])


def centreline_reach(lmap: LatticeMap, mold: Mold, gate: Opening) -> float:
    """How deep along the gate's centre line the map is wetted without a gap, m."""
    c, _, n, wall = gate_frame(mold, gate)
    s, t = line_fill_time(lmap, c, n, wall if math.isfinite(wall) else mold.size(),
                          min_weight=0.74)  # at most a quarter spacing past the last wet node
    return reached_depth(s, t)


def front_profile(lmap: LatticeMap, mold: Mold, gate: Opening, t_star: float,
                  u: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Depth of the front fill_time = t_star below the gate, as a function of u along the gate.

    For each u, the line from the gate's edge (centre + u tangent) along the inward normal is
    followed from its first wetted sample; the front depth is where the fill time first exceeds
    t_star (linear between samples). nan where that line is not wetted by t_star at its start,
    where it meets a hole, a wall or a dry node first, or where the front has reached the far
    wall. Pass `lmap.with_dry_as(t_end)` to let the front end at never-wetted nodes.
    Returns (u, depth) in m; u defaults to the mold's extent along the gate at dx/4 steps."""
    c, tan, n, _ = gate_frame(mold, gate)
    if u is None:
        proj = (mold.outline - c) @ tan
        u = np.arange(proj.min(), proj.max() + 1e-12, lmap.dx / 4.0)
    depth = np.full(u.shape, np.nan)
    for k, uk in enumerate(u):
        o = c + uk * tan
        wall = mold.ray_distance(o - 1e-9 * n, n)
        if not math.isfinite(wall):
            continue
        s, t = line_fill_time(lmap, o, n, wall)
        ok = np.isfinite(t)
        if not ok.any():
            continue
        first = int(np.argmax(ok))
        if t[first] > t_star:
            continue
        rest = t[first:]
        above = np.nonzero(~(rest <= t_star))[0]  # nan (dry, hole) counts as beyond
        if not above.size:
            continue  # the front has reached the far wall here
        j = first + above[0]
        if not np.isfinite(t[j]):
            continue  # a hole or a wall before the front
        t0, t1 = t[j - 1], t[j]
        frac = (t_star - t0) / (t1 - t0) if t1 > t0 else 0.0
        depth[k] = s[j - 1] + frac * (s[j] - s[j - 1])
    return u, depth


def profile_width(u: np.ndarray, depth: np.ndarray) -> float | None:
    """Extent along the gate of the defined part of a front profile, m (None if empty)."""
    ok = np.isfinite(depth)
    return float(u[ok].max() - u[ok].min()) if ok.any() else None


def profile_difference(depth_ref: np.ndarray, depth: np.ndarray) -> dict:
    """max and RMS of |depth - depth_ref| where both are defined (m), and how many samples."""
    both = np.isfinite(depth_ref) & np.isfinite(depth)
    if not both.any():
        return {"max_m": None, "rms_m": None, "samples": 0}
    d = depth[both] - depth_ref[both]
    return {"max_m": float(np.max(np.abs(d))), "rms_m": float(np.sqrt(np.mean(d * d))),
            "samples": int(both.sum())}
