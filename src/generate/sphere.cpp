// Unit sphere: a Platonic solid with triangular faces, n-sected and projected radially.
#include "surface_kinds.hpp"

#include <cmath>

namespace erlangen::generate {

namespace {

TriangleMesh icosahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.positions = {{-1, phi, 0},  {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi},  {0, 1, phi},
                 {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  m.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return m;
}

TriangleMesh octahedron() {
  TriangleMesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

TriangleMesh projected(const TriangleMesh& base, int n) {
  TriangleMesh m = subdivide_edges(base, n);
  for (Vec3& p : m.positions) p.normalize();
  return m;
}

// The n >= 1 for which base_faces * n^2 is closest to the target (relative error).
int best_resolution(long target, long base_faces) {
  const int n = std::max(1, int(std::sqrt(double(target) / double(base_faces))));
  const double below = double(target) / double(base_faces * n * n);
  const double above = double(base_faces) * (n + 1) * (n + 1) / double(target);
  return below <= above ? n : n + 1;
}

double relative_error(long faces, long target) { return std::abs(double(faces - target)) / double(target); }

}  // namespace

TriangleMesh icosphere(int n) { return projected(icosahedron(), n); }

TriangleMesh make_sphere(long target_faces) {
  // 20 n^2 faces. Consecutive counts are more than 20% apart for n < 10, so where the
  // icosahedral count misses the target by more than 5% the octahedron (8 n^2 faces, corner
  // angles ~45 degrees at its 6 valence-4 vertices) is used if it comes closer.
  const int ni = best_resolution(target_faces, 20);
  const long fi = 20L * ni * ni;
  if (relative_error(fi, target_faces) > 0.05) {
    const int no = best_resolution(target_faces, 8);
    if (relative_error(8L * no * no, target_faces) < relative_error(fi, target_faces))
      return projected(octahedron(), no);
  }
  return icosphere(ni);
}

}  // namespace erlangen::generate
