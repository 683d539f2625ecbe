#pragma once
// The seeding of a 3D part for ParaView, before anything runs: where the resin, the walls, the gates'
// buffers and the vents' air are, and which of the part's faces each gate and vent covers.
#include <filesystem>
#include <vector>

#include "geometry/part_boundary.hpp"
#include "geometry/part_openings.hpp"
#include "geometry/part_seeding.hpp"

namespace lcmsph {

// Writes into `dir` (created if need be):
// - seeding.vtp: every node as a vertex, with the point arrays kind (UInt8, as ParticleKind: 0 resin,
//   1 wall, 2 a gate's buffer, 3 a vent's ambient air), opening (Int32: the gate or vent, in the case's
//   order, gates first; -1 for resin and walls) and depth (Float64, m from the part's surface; 0 for
//   resin);
// - surface.vtp: the part's surface triangles, with the cell arrays face (Int32, the file's surface
//   entity) and opening (Int32, the gate or vent whose surface holds the triangle's centroid, or -1).
// Each file is written atomically. Throws OutputError.
void write_part_seeding(const std::filesystem::path& dir, const SeededPart& part, const PartOpenings& openings,
                        const std::vector<BoundaryNode>& boundary);

// A run's fill-time map for ParaView: the cavity nodes as vertices with the point array fill_time_s
// (NaN for a node the resin never reached). Written atomically; throws OutputError.
void write_part_fill_times(const std::filesystem::path& file, const std::vector<Vec3>& nodes,
                           const std::vector<double>& fill_times);

}  // namespace lcmsph
