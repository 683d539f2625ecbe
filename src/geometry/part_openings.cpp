#include "geometry/part_openings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/closed_surface.hpp"
#include "geometry/part_seeding.hpp"
#include "geometry/triangle_queries.hpp"

namespace lcmsph {
namespace {

constexpr double kDiscFacing = 0.70710678118654752;  // a disc or rectangle takes the faces within 45 degrees of its normal

Vec3 outward_normal(const SurfaceMesh& mesh, std::uint32_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3 n = cross(mesh.vertices[tri[1]] - mesh.vertices[tri[0]], mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
  const double length = norm(n);
  return length > 0.0 ? (1.0 / length) * n : n;
}

double triangle_area(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * norm(cross(b - a, c - a)); }

// The distance from p to the surface, and whether p is inside the part (the nearest triangle's outward
// normal points away from it).
struct SurfaceSide {
  double distance;
  bool inside;
};
SurfaceSide side_of_surface(const SurfaceMesh& mesh, Vec3 p) {
  SurfaceSide best{INFINITY, false};
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 q = closest_point_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const double d = norm(p - q);
    if (d < best.distance) best = {d, dot(p - q, outward_normal(mesh, t)) < 0.0};
  }
  return best;
}

// Why an opening of `place` covers none of the part's surface.
std::string uncovered(const PartPlace& place, const LengthUnit& unit) {
  switch (place.shape) {
    case PartPlaceShape::surface:
      return fmt::format("the surface '{}' has no triangles", place.surface);
    case PartPlaceShape::rectangle:
      return fmt::format("no face facing its normal of the part's surface lies within the rectangle ({:.4g} x {:.4g} {}) "
                         "at {}",
                         place.length / unit.metres, place.width / unit.metres, unit.name, in_unit(place.centre, unit));
    default:
      return fmt::format("no {} of the part's surface lies within {:.4g} {} of {}",
                         place.shape == PartPlaceShape::disc ? "face facing its normal" : "part",
                         place.radius / unit.metres, unit.name, in_unit(place.centre, unit));
  }
}

}  // namespace

bool in_region(const PartPlace& place, Vec3 p) {
  const Vec3 d = p - place.centre;
  if (place.shape != PartPlaceShape::rectangle) return dot(d, d) <= place.radius * place.radius;
  const Vec3 across = cross(place.normal, place.along);
  const double depth = 0.5 * std::max(place.length, place.width);
  return std::abs(dot(d, place.along)) <= 0.5 * place.length && std::abs(dot(d, across)) <= 0.5 * place.width &&
         std::abs(dot(d, place.normal)) <= depth;
}

double region_reach(const PartPlace& place) {
  if (place.shape != PartPlaceShape::rectangle) return place.radius;
  const double depth = 0.5 * std::max(place.length, place.width);
  return std::sqrt(0.25 * place.length * place.length + 0.25 * place.width * place.width + depth * depth);
}

namespace {

double area_in_region(Vec3 a, Vec3 b, Vec3 c, const PartPlace& place, double reach, double leaf) {
  if (in_region(place, a) && in_region(place, b) && in_region(place, c)) return triangle_area(a, b, c);  // convex
  const Vec3 q = closest_point_on_triangle(place.centre, a, b, c);
  if (dot(q - place.centre, q - place.centre) > reach * reach) return 0.0;
  if (std::max({norm(b - a), norm(c - b), norm(a - c)}) < leaf)
    return in_region(place, (1.0 / 3.0) * (a + b + c)) ? triangle_area(a, b, c) : 0.0;
  const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
  return area_in_region(a, ab, ca, place, reach, leaf) + area_in_region(ab, b, bc, place, reach, leaf) +
         area_in_region(ca, bc, c, place, reach, leaf) + area_in_region(ab, bc, ca, place, reach, leaf);
}

}  // namespace

double area_in_region(Vec3 a, Vec3 b, Vec3 c, const PartPlace& place) {
  const double reach = region_reach(place);
  return area_in_region(a, b, c, place, reach, 1e-3 * reach);
}

PartOpenings::PartOpenings(const SurfaceMesh& mesh, const std::vector<GateSpec>& gates,
                           const std::vector<VentSpec>& vents, const LengthUnit& unit, double spacing)
    : mesh_(mesh), neighbour_(edge_neighbours(mesh)) {
  for (const GateSpec& g : gates) openings_.push_back({g.name, true, g.part, {}, 0.0});
  for (const VentSpec& v : vents) openings_.push_back({v.name, false, v.part, {}, 0.0});
  gates_ = gates.size();
  for (PartOpening& o : openings_) {
    const std::string entry = fmt::format("{}.{}", o.gate ? "gate" : "vent", o.name);
    const std::string key = entry + (o.place.shape == PartPlaceShape::surface ? ".surface" : ".centre");
    if (o.place.shape == PartPlaceShape::surface) {
      const auto named = mesh.named_surfaces.find(o.place.surface);
      if (named == mesh.named_surfaces.end()) {
        std::vector<std::string> names;
        for (const auto& [name, faces] : mesh.named_surfaces) names.push_back(name);
        throw PartError(key, fmt::format("the part's file has no surface named '{}' ({})", o.place.surface,
                                         names.empty() ? std::string("it names none")
                                                       : fmt::format("it names '{}'", fmt::join(names, "', '"))));
      }
      o.faces.insert(named->second.begin(), named->second.end());
    }
    if (o.place.is_port()) {
      const SurfaceSide side = side_of_surface(mesh, o.place.centre);
      const double r = o.place.radius;
      if (o.place.shape == PartPlaceShape::sphere_port && !(side.inside && side.distance > r))
        throw PartError(key, fmt::format("the port's sphere (centre {}, radius {:.4g} {}) does not lie inside the part",
                                         in_unit(o.place.centre, unit), r / unit.metres, unit.name));
      if (o.place.shape == PartPlaceShape::hemisphere_port && !(side.distance <= spacing))
        throw PartError(key, fmt::format("the hemisphere's centre {} is {:.4g} {} from the part's surface: put it on a "
                                         "wall (within a spacing)",
                                         in_unit(o.place.centre, unit), side.distance / unit.metres, unit.name));
      o.area = (o.place.shape == PartPlaceShape::sphere_port ? 4.0 : 2.0) * std::numbers::pi * r * r;
      continue;
    }
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
      if (o.place.shape == PartPlaceShape::surface) {
        if (o.faces.count(mesh.face_of_triangle[t])) o.area += triangle_area(a, b, c);
      } else if (o.place.shape == PartPlaceShape::ball || dot(outward_normal(mesh, t), o.place.normal) >= kDiscFacing) {
        o.area += area_in_region(a, b, c, o.place);
      }
    }
    if (!(o.area > 0.0)) throw PartError(key, uncovered(o.place, unit));
  }
}

bool PartOpenings::covers(const PartOpening& o, Vec3 q, std::uint32_t t) const {
  switch (o.place.shape) {
    case PartPlaceShape::surface:
      return o.faces.count(mesh_.face_of_triangle[t]) != 0;
    case PartPlaceShape::disc:
    case PartPlaceShape::rectangle:
      if (dot(outward_normal(mesh_, t), o.place.normal) < kDiscFacing) return false;
      [[fallthrough]];
    case PartPlaceShape::ball:
      return in_region(o.place, q);
    default:
      return false;
  }
}

bool PartOpenings::covers_around(const PartOpening& o, Vec3 q, std::uint32_t t) const {
  if (!covers(o, q, t)) return false;
  // q's barycentric coordinates in t: a zero one puts q on the opposite edge.
  const auto& tri = mesh_.triangles[t];
  const Vec3 &a = mesh_.vertices[tri[0]], &b = mesh_.vertices[tri[1]], &c = mesh_.vertices[tri[2]];
  const Vec3 n = cross(b - a, c - a);
  const double whole = dot(n, n);
  const double weight[3] = {dot(cross(c - b, q - b), n) / whole, dot(cross(a - c, q - c), n) / whole,
                            dot(cross(b - a, q - a), n) / whole};
  constexpr double kOnEdge = 1e-9;
  for (int v = 0; v < 3; ++v) {
    if (weight[v] > kOnEdge) continue;
    const int edge = (v + 1) % 3;  // the edge opposite vertex v runs from vertex v + 1 to v + 2
    if (!covers(o, q, neighbour_[t][static_cast<std::size_t>(edge)])) return false;
  }
  return true;
}

int PartOpenings::at(Vec3 q, std::uint32_t t) const {
  for (std::size_t k = 0; k < openings_.size(); ++k)
    if (covers_around(openings_[k], q, t)) return static_cast<int>(k);
  return -1;
}

int PartOpenings::port_at(Vec3 p) const {
  for (std::size_t k = 0; k < gates_; ++k) {
    const PartPlace& place = openings_[k].place;
    if (place.is_port() && dot(p - place.centre, p - place.centre) < place.radius * place.radius)
      return static_cast<int>(k);
  }
  return -1;
}

}  // namespace lcmsph
