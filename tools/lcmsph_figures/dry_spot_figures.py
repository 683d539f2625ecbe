"""The dry spots on a run's figures: on the snapshots, marked where each spot was at that time;
on the fill-time map, outlined (or marked) with their area and air pressure. The readers are in
run_data.py, the drawing primitives in drawing.py."""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D

from .drawing import (KPA, draw_dry_spot_label, draw_dry_spot_marker, draw_dry_spot_outline,
                      dry_spot_marker_handle, dry_spot_outline_handle, fmt_time)
from .fill_map import LatticeMap, NotALatticeError, grow_within, lattice_map
from .run_data import DrySpot, RunData

CM2 = 1e4  # square metres -> square centimetres


def dry_spot_text(number: int, area: float, pressure: float) -> str:
    """'dry spot 1: 19.9 cm², 99.8 kPa': the area and the air's pressure relative to ambient."""
    return f"dry spot {number}: {area * CM2:.3g} cm², {pressure * KPA:.3g} kPa"


def snapshot_dry_spot_handles(run: RunData, times) -> list[Line2D]:
    """The snapshot figure's legend entry for the dry spots: one if any spot is there at one of
    the panels' times, else none."""
    if any(_dry_spots_at(run, t) for t in times):
        return [dry_spot_marker_handle("dry spot (area, air pressure at that time)")]
    return []


def draw_dry_spots_on_snapshot(ax, run: RunData, locate: DrySpotLocator, t: float) -> list[int]:
    """A marker, with its area and air pressure at time t, for each dry spot there at t, where
    `locate` puts it. Returns the numbers of the spots marked."""
    spots = _dry_spots_at(run, t)
    for spot in spots:
        draw_dry_spot_marker(ax, run.mold, locate(spot, t),
                             dry_spot_text(spot.number, spot.area_at(t), spot.pressure_at(t)),
                             fontsize=6.5)
    return [spot.number for spot in spots]


def _dry_spots_at(run: RunData, t: float) -> list[DrySpot]:
    """The dry spots that had formed and were not yet filled at time t."""
    return [s for s in run.dry_spots if s.exists_at(t)]


class DrySpotLocator:
    """Where a dry spot is at time t, for its marker on a snapshot. summary.json only gives where
    it was trapped, and a spot can drift far from there as the resin squeezes it (towards a vent,
    say), which would leave the marker on resin. So, where the fill-time map allows: the centroid
    of the nodes not yet wetted at t that are joined to the spot's nodes in dry_spots.csv (a spot
    that lasted) or, for a spot filled before the end, that lie in the region it was trapped in.
    Where that region's area disagrees with the spot's recorded area at t, or there is no map,
    the place where it was trapped."""

    def __init__(self, run: RunData):
        self.lm = None
        self.end_nodes: dict[int, np.ndarray] = {}
        nodes = run.fill_time
        if not run.dry_spots or nodes is None or nodes.x.size == 0:
            return
        try:
            self.lm = lattice_map(nodes.x, nodes.y, nodes.t, run.spacing)
        except NotALatticeError:
            return
        spots = run.dry_spot_nodes
        for index in sorted(set(spots.spot.tolist())) if spots is not None else []:
            try:
                self.end_nodes[index] = self.lm.mask_of(*spots.of_spot(index))
            except NotALatticeError:
                pass

    def __call__(self, spot: DrySpot, t: float) -> tuple[float, float]:
        lm = self.lm
        if lm is None:
            return spot.centroid
        region = lm.unwetted_at(t)
        seed = self.end_nodes.get(spot.number - 1)
        if seed is not None:
            here = grow_within(seed, region)
        else:
            here = self._trapped_region(spot) & region
        area = spot.area_at(t)
        if not here.any() or abs(here.sum() * lm.dx ** 2 - area) > max(0.25 * area,
                                                                        4 * lm.dx ** 2):
            return spot.centroid
        j, i = np.nonzero(here)
        return float(lm.xc[i].mean()), float(lm.yc[j].mean())

    def _trapped_region(self, spot: DrySpot) -> np.ndarray:
        """The nodes not yet wetted when the spot formed, joined to the one nearest its centroid
        then (none if that is more than two spacings away)."""
        lm = self.lm
        region = lm.unwetted_at(spot.formed)
        seed = np.zeros(region.shape, dtype=bool)
        j, i = np.nonzero(region)
        if i.size:
            d2 = (lm.xc[i] - spot.centroid[0]) ** 2 + (lm.yc[j] - spot.centroid[1]) ** 2
            k = int(np.argmin(d2))
            if d2[k] <= (2 * lm.dx) ** 2:
                seed[j[k], i[k]] = True
        return grow_within(seed, region)


def draw_dry_spots_on_map(ax, run: RunData, lm: LatticeMap | None,
                          notes: list[str]) -> tuple[list[Line2D], dict]:
    """The dry spots on the fill-time map: each one that lasted to the end outlined round its
    nodes in dry_spots.csv (put on the map's lattice lm) and labelled with its area and air
    pressure at the end; each one without nodes there (filled before the end, or no usable
    dry_spots.csv) marked where it was trapped. Returns the legend handles (none without
    spots) and the spots' numbers, {"outlined": [...], "marked": [...]}."""
    outlined: set[int] = set()
    nodes = run.dry_spot_nodes
    if nodes is not None and nodes.x.size:
        if lm is None:
            notes.append(f"{nodes.path}: fill_time.csv is not on a lattice: dry-spot outlines "
                         "left out")
        else:
            outlined = _outline_dry_spots(ax, run, lm, notes)
    marked = [s for s in run.dry_spots if s.number - 1 not in outlined]
    if nodes is not None and lm is not None:
        listed = set(nodes.spot.tolist())
        for spot in marked:
            if spot.filled is None and spot.number - 1 not in listed:
                notes.append(f"{nodes.path} lists no nodes of spot {spot.number - 1} (dry spot "
                             f"{spot.number}), which lasted to the end: marked where it was "
                             "trapped")
    for spot in marked:
        text = (f"dry spot {spot.number} (filled at {fmt_time(spot.filled)} s)"
                if spot.filled is not None else dry_spot_text(spot.number, spot.area,
                                                              spot.pressure))
        draw_dry_spot_marker(ax, run.mold, spot.centroid, text)
    handles = []
    if outlined:
        handles.append(dry_spot_outline_handle("dry spot at the end (area, air pressure)"))
    if marked:
        filled = all(s.filled is not None for s in marked)
        handles.append(dry_spot_marker_handle("dry spot filled before the end (where it was "
                                              "trapped)" if filled else
                                              "dry spot (where it was trapped)"))
    return handles, {"outlined": sorted(index + 1 for index in outlined),
                     "marked": [spot.number for spot in marked]}


def _outline_dry_spots(ax, run: RunData, lm: LatticeMap, notes: list[str]) -> set[int]:
    """Outline and label each spot of dry_spots.csv on lm; returns the indices drawn. A spot
    whose nodes are off the lattice is left to the caller (a marker), with a note."""
    nodes = run.dry_spot_nodes
    by_index = {s.number - 1: s for s in run.dry_spots}
    drawn = set()
    for index in sorted(set(nodes.spot.tolist())):
        x, y = nodes.of_spot(index)
        try:
            inside = lm.mask_of(x, y)
        except NotALatticeError as e:
            notes.append(f"{nodes.path}: spot {index}: {e}; marked at its centroid instead")
            continue
        draw_dry_spot_outline(ax, lm.xc, lm.yc, inside)
        spot = by_index.get(index)
        if spot is None:
            notes.append(f"{nodes.path}: spot {index} is not in summary.json's dry_spots")
            text = f"dry spot {index + 1}"
        else:
            text = dry_spot_text(spot.number, spot.area, spot.pressure)
        half = 0.5 * lm.dx
        box = (x.min() - half, x.max() + half, y.min() - half, y.max() + half)
        draw_dry_spot_label(ax, run.mold, box, (float(x.mean()), float(y.mean())), text)
        drawn.add(index)
    return drawn
