#pragma once
// The gates and vents of a 3D part, found on its surface: the named surfaces of the file, the surface
// within a ball or a disc, and the ports cut out of the part.
#include <set>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geometry/cad_surface.hpp"
#include "geometry/solid_lattice.hpp"

namespace lcmsph {

struct PartOpening {
  std::string name;
  bool gate = true;
  PartPlace place;
  std::set<int> faces;     // shape surface: the file's surface entities of the named surface
  double area = 0.0;       // m^2: of the part's surface it covers; a port's, of its sphere inside the part
};

class PartOpenings {
 public:
  // `mesh` oriented outward (orient_outward()). Throws PartError (key "gate.NAME" or "vent.NAME") for a
  // named surface the file does not have (naming those it has), an opening that covers none of the
  // surface, a sphere port that does not lie inside the part and a hemisphere port whose centre is not
  // on its surface (within `spacing`).
  PartOpenings(const SurfaceMesh& mesh, const std::vector<GateSpec>& gates, const std::vector<VentSpec>& vents,
               const LengthUnit& unit, double spacing);

  // The gates, then the vents, in the case's order.
  const std::vector<PartOpening>& all() const { return openings_; }
  std::size_t gates() const { return gates_; }

  // The opening whose buffer (or ambient air) holds a node outside the part whose nearest surface point
  // is q, on triangle t: gates before vents, in order; -1 for a wall. Where q lies on an edge or a vertex
  // of t, the triangles across them must be the opening's too: a node beside an opening's rim is a wall,
  // one behind the edge between two of its facets is the opening's (the 3D form of a 2D gate's region,
  // the strip straight behind its segment). Ports are not on the part's surface: never returned here.
  int at(Vec3 q, std::uint32_t t) const;
  // The port holding p (inside its sphere), or -1.
  int port_at(Vec3 p) const;

 private:
  bool covers(const PartOpening& o, Vec3 q, std::uint32_t t) const;
  bool covers_around(const PartOpening& o, Vec3 q, std::uint32_t t) const;  // t and the triangles q touches
  const SurfaceMesh& mesh_;
  std::vector<std::array<std::uint32_t, 3>> neighbour_;
  std::vector<PartOpening> openings_;
  std::size_t gates_ = 0;
};

// Whether p lies in the region an opening of a primitive shape takes its surface from: the ball of a
// ball or a disc; the box of a rectangle (its length and width, as deep as half its longer side on
// either side of its plane). Such a region is convex and lies within region_reach() of the centre.
bool in_region(const PartPlace& place, Vec3 p);
double region_reach(const PartPlace& place);

// The area of triangle abc within the region of `place`: whole triangles inside or outside at once, the
// others split in four until their edges are shorter than 1e-3 of the region's reach, these leaves
// counted by their centroids. The leaves along the region's rim err by half a leaf at most, so the
// area is good to about 1e-3 of the region's (a disc of radius r: 2 pi r x 0.5e-3 r against pi r^2).
double area_in_region(Vec3 a, Vec3 b, Vec3 c, const PartPlace& place);

}  // namespace lcmsph
