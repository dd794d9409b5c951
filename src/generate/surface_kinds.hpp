// Internal: one generator per SurfaceKind, plus the small pieces they share. Each generator gets
// options already validated by generate_surface() and returns plain positions and outward
// (counter-clockwise seen from outside, or from +z for planar kinds) triangles.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <Eigen/Geometry>  // cross products

#include <vector>

namespace erlangen::generate {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
};

// Splits every triangle into n^2 by cutting each edge into n equal parts. Points on a shared
// edge are created once, so the result is conforming; new points are placed linearly and the
// caller projects them onto the surface. Input vertices keep their indices (0..V-1) and each
// triangle's orientation is preserved.
TriangleMesh subdivide_edges(const TriangleMesh& coarse, int n);

// Triangles of a triangular lattice with `columns` vertices per row, periodic along rows. Row j
// is shifted by half a column when j is odd, so equal spacing `a` along rows and `a*sqrt(3)/2`
// between rows gives equilateral triangles. Vertex (i, j) has index j*columns + i. With
// `periodic_rows` the last row connects back to row 0 (`rows` must be even for the shifts to
// match); otherwise there are rows-1 bands of triangles. Triangles are counter-clockwise in the
// (column, row) plane.
std::vector<Triangle> lattice_triangles(int columns, int rows, bool periodic_rows);

// The n-sected icosahedron projected onto the unit sphere; vertices 0..11 are the icosahedron's.
TriangleMesh icosphere(int n);

TriangleMesh make_sphere(long target_faces);
TriangleMesh make_torus(long target_faces, double major_radius, double minor_radius);
TriangleMesh make_genus_surface(long target_faces, int genus);
TriangleMesh make_disk(long target_faces);
TriangleMesh make_annulus(long target_faces, double inner_radius);
TriangleMesh make_pants(long target_faces);

}  // namespace erlangen::generate
