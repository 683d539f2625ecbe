#pragma once
// Closed surfaces built in code for the tests of 3D parts, each with outward triangles and one face
// (face_of_triangle 1): shapes whose volumes, areas and lattice counts are known exactly.
#include "geometry/cad_surface.hpp"

namespace lcmsph::test_surfaces {

// face_of_triangle set to 1 for every triangle.
SurfaceMesh finished(SurfaceMesh m);
// An axis-parallel box; its faces are the entities 1 (z low), 2 (z high), 3 (y low), 4 (y high), 5 (x low),
// 6 (x high) when `numbered_faces`, else all 1.
SurfaceMesh box(Vec3 lo, Vec3 hi, bool numbered_faces = false);
// |x - c.x| + |y - c.y| + |z - c.z| <= r.
SurfaceMesh octahedron(Vec3 c, double r);
// The icosahedron subdivided `levels` times, on the sphere of radius r.
SurfaceMesh sphere(Vec3 c, double r, int levels);
// A slab of thickness t between two planes with unit normal n, 40 dx square.
SurfaceMesh tilted_slab(double t, Vec3 n, double dx);
// By the divergence theorem.
double enclosed_volume(const SurfaceMesh& m);

}  // namespace lcmsph::test_surfaces
