#pragma once
// What a run on a 3D part will cost (solvers/run_cost.hpp for 2D), judged from the part's surface
// before it is seeded, so that a part of 10^9 particles is refused before it allocates them: the
// particles (the volume over dx^3, and the wall band over the surface), the steps (the front moving
// darcy.courant h a step over the flow length), memory and wall time at the throughput measured on
// the 2-core reference machine (docs/3d-parts.md).
#include <vector>

#include "case/case.hpp"
#include "geometry/cad_surface.hpp"
#include "solvers/run_cost.hpp"

namespace lcmsph {

struct PartCost {
  RunCost run;
  double cavity_particles = 0.0, boundary_particles = 0.0;
  double flow_length = 0.0;  // m: the farthest corner of the part's box from a gate
  double fill_time = 0.0;    // s: an estimate (velocity gates: the pore volume over their rate)
};

// `surface` closed and oriented (read_part_surface); `gate_areas` per gate, m^2 (PartOpenings).
PartCost estimate_part_run_cost(const Case& c, const SurfaceMesh& surface, const std::vector<double>& gate_areas);

// Memory beyond 80 % of `memory_available`, more than a week of wall time, output beyond
// `disk_available` (<= 0: not checked).
std::vector<CostRefusal> part_cost_refusals(const Case& c, const PartCost& cost, double memory_available,
                                            double disk_available);

}  // namespace lcmsph
