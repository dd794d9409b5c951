// Torus of revolution as a triangular lattice in conformal coordinates.
//
// With u the angle around the z axis and v the angle around the tube, the metric is
// (R + r cos v)^2 du^2 + r^2 dv^2. The conformal latitude psi, d psi = r dv / (R + r cos v), makes
// it (R + r cos v)^2 (du^2 + d psi^2): a flat torus 2 pi x Psi scaled by a smooth factor, so a
// lattice of equilateral triangles in (u, psi) stays near-equilateral on the surface.
#include "surface_kinds.hpp"

#include <cmath>
#include <numbers>

namespace erlangen::generate {

TriangleMesh make_torus(long target_faces, double major_radius, double minor_radius) {
  const double pi = std::numbers::pi;
  const double R = major_radius, r = minor_radius;
  const double c = std::sqrt(R * R - r * r) / r;
  const double period = 2.0 * pi / c;  // Psi, the period of psi
  const double a = std::sqrt((R + r) / (R - r));

  // 2 columns rows faces; rows (even, for the lattice shifts) spaced sqrt(3)/2 of the columns.
  const double aspect = std::sqrt(3.0) * pi / period;  // columns per row for equilateral
  int rows = 2 * int(std::lround(std::sqrt(double(target_faces) / (2.0 * aspect)) / 2.0));
  rows = std::max(rows, 4);
  const int columns = std::max(3, int(std::lround(double(target_faces) / (2.0 * rows))));

  TriangleMesh m;
  m.positions.reserve(std::size_t(rows) * columns);
  for (int j = 0; j < rows; ++j) {
    // Rows at cell centres, never at psi = +-Psi/2 where the tangent below is singular.
    const double psi = -period / 2.0 + (j + 0.5) * period / rows;
    const double v = 2.0 * std::atan(a * std::tan(c * psi / 2.0));
    const double ring = R + r * std::cos(v);
    for (int i = 0; i < columns; ++i) {
      const double u = 2.0 * pi * (i + 0.5 * (j % 2)) / columns;
      m.positions.emplace_back(ring * std::cos(u), ring * std::sin(u), r * std::sin(v));
    }
  }
  // d/du x d/dpsi points away from the tube's core circle, so lattice order is outward.
  m.triangles = lattice_triangles(columns, rows, true);
  return m;
}

}  // namespace erlangen::generate
