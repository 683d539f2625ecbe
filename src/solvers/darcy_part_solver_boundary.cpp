// The 3D part's Darcy solver's boundaries (darcy_part_solver.hpp): the velocity gates' columns, the
// buffer pairs cut beside their openings, and the walls' and vents' images across the surface.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "geometry/triangle_queries.hpp"
#include "solvers/darcy_part_solver.hpp"

namespace lcmsph {

// A velocity gate's buffer in columns, each one unknown pressure fed its share of the gate's flux, as
// the 2D gates' (boundary/darcy_gates): the paper's gate drives the resin at a uniform velocity U over
// its surface (one pressure over the whole gate puts more of the flux at its ends, for a lower gate
// pressure: 0.4 % on case 1 extruded). A column is the buffer nodes whose feet on the surface lie in one
// lattice cell. A port is one column: its resin is a reservoir at one pressure, the pump setting the
// rate.
void DarcyPartSolver::build_gate_columns() {
  const Particles& P = particles_;
  std::map<std::array<int, 4>, std::int32_t> column_at;
  column_of_.assign(P.size(), -1);
  gate_columns_.assign(gate_specs_.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const auto g = static_cast<std::size_t>(P.tag[i]);
    if (gate_specs_[g].drive != GateDrive::velocity) continue;
    std::array<int, 4> key{static_cast<int>(g), 0, 0, 0};
    if (!openings_.all()[g].place.is_port()) {
      const Vec3 foot = Vec3{P.x[i], P.y[i], P.z[i]} + static_cast<double>(depth_[i]) * inward_[i];
      for (int a = 0; a < 3; ++a) key[static_cast<std::size_t>(a) + 1] = static_cast<int>(std::floor((foot[a] - part_.lattice.origin[a]) / dx_));
    }
    const auto [at, added] = column_at.emplace(key, static_cast<std::int32_t>(column_gate_.size()));
    if (added) {
      column_gate_.push_back(static_cast<std::uint32_t>(g));
      ++gate_columns_[g];
    }
    column_of_[i] = at->second;
  }
  column_pressure_.assign(column_gate_.size(), 0.0);
}

// A gate's buffer feeds the part through its opening only: a pair from a buffer node to a cavity node
// or a wall (tied to its image inside) that crosses the part's surface beside the opening is cut (both
// ways), as the 2D gates cut theirs (boundary/darcy_gates). The crossing is where the pair meets the
// buffer node's tangent plane of the surface; the opening there is the one PartOpenings::at gives its
// nearest surface point. Left, a gate of case 1 extruded fed the nodes beyond its ends, a wider gate:
// its pressure 1.5 % lower.
void DarcyPartSolver::cut_pairs_outside_gates() {
  const Particles& P = particles_;
  const SurfaceMesh& mesh = part_.surface;
  const TriangleBins bins(mesh, 2.0 * kernel_.support());
  auto outside = [&](std::size_t b, std::size_t j) {
    const auto gate = static_cast<std::size_t>(P.tag[b]);
    if (openings_.all()[gate].place.is_port()) return false;
    const Vec3 xb{P.x[b], P.y[b], P.z[b]}, xj{P.x[j], P.y[j], P.z[j]};
    const double along = dot(xj - xb, inward_[b]);
    if (!(along > 0.0)) return true;
    const Vec3 q = xb + (depth_[b] / along) * (xj - xb);
    const NearestSurfacePoint foot = nearest_surface_point(mesh, bins, q, 2.0 * kernel_.support());
    return foot.triangle < 0 ||
           openings_.at(foot.point, static_cast<std::uint32_t>(foot.triangle)) != static_cast<int>(gate);
  };
  for (std::size_t b = 0; b < P.size(); ++b) {
    if (P.kind[b] != ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[b]; k < lists_.offsets[b + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      const bool target = cavity(j) || P.kind[j] == ParticleKind::wall;  // a wall stands for its image
      if (!target || conductance_[k] == 0.0f || !outside(b, j)) continue;
      conductance_[k] = 0.0f;
      for (std::uint32_t r = lists_.offsets[j]; r < lists_.offsets[j + 1]; ++r)
        if (lists_.indices[r] == b) conductance_[r] = 0.0f;
    }
  }
}

// Each ambient node's and wall's mirror image across the surface, on the lattice (see assign_roles): a
// wall's only across a face, its foot inside a triangle (where it lies beside an edge or a corner, the
// node across is no reflection of it: tied to it, the walls round a duct's gate end carried the gate's
// resin past the cut pairs, its pressure 22 % low).
void DarcyPartSolver::find_vent_mirrors() {
  const Particles& P = particles_;
  const SurfaceMesh& mesh = part_.surface;
  const TriangleBins bins(mesh, 2.0 * kernel_.support());
  auto across_a_face = [&](Vec3 foot, Vec3 inward) {
    const NearestSurfacePoint q = nearest_surface_point(mesh, bins, foot, 0.01 * dx_);
    if (q.triangle < 0) return false;
    const auto& t = mesh.triangles[static_cast<std::size_t>(q.triangle)];
    const Vec3 n = cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    return std::abs(dot(n, inward)) >= 0.999 * norm(n);
  };
  std::unordered_map<std::int64_t, std::uint32_t> cavity_node;
  auto key = [](const LatticeIndex& n) {
    return (static_cast<std::int64_t>(n[2]) * (1 << 21) + n[1]) * (1 << 21) + n[0];
  };
  for (std::size_t i = 0; i < P.size(); ++i)
    if (cavity(i)) cavity_node.emplace(key(nodes_[i]), static_cast<std::uint32_t>(i));
  vent_mirrors_.clear();
  wall_mirror_.assign(P.size(), -1);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool wall = P.kind[i] == ParticleKind::wall;
    if (!(ambient(i) || wall) || !(depth_[i] > 0.0f)) continue;
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    const Vec3 foot = x + static_cast<double>(depth_[i]) * inward_[i];
    const Vec3 image = x + (2.0 * depth_[i]) * inward_[i];
    LatticeIndex m;
    for (int a = 0; a < 3; ++a) m[a] = static_cast<int>(std::floor((image[a] - part_.lattice.origin[a]) / dx_));
    const auto found = cavity_node.find(key(m));
    if (found == cavity_node.end()) continue;
    const std::uint32_t r = found->second;
    if (wall) {
      if (across_a_face(foot, inward_[i])) wall_mirror_[i] = static_cast<std::int32_t>(r);
      continue;
    }
    const double mirror_depth = dot(Vec3{P.x[r], P.y[r], P.z[r]} - foot, inward_[i]);
    if (!(mirror_depth > 0.0)) continue;
    vent_mirrors_.push_back({static_cast<std::uint32_t>(i), r, depth_[i] / mirror_depth});
  }
}

}  // namespace lcmsph
