// Planar kinds in the z = 0 plane, triangles counter-clockwise seen from +z.
#include "surface_kinds.hpp"

#include <cmath>
#include <numbers>

namespace erlangen::generate {

TriangleMesh make_disk(long target_faces) {
  // The n-sected hexagon of 6 equilateral triangles, 6 n^2 faces. Its ring j (6j vertices on the
  // hexagon of "radius" j) is placed on the circle of radius j/n at equal angles: unlike a radial
  // projection this keeps boundary spacing uniform, and corner angles stay above ~44 degrees.
  const double pi = std::numbers::pi;
  int n = std::max(1, int(std::sqrt(double(target_faces) / 6.0)));
  if (6.0 * (n + 1) * (n + 1) / double(target_faces) < double(target_faces) / (6.0 * n * n)) ++n;

  TriangleMesh m;
  m.positions.reserve(std::size_t(3) * n * (n + 1) + 1);
  m.positions.emplace_back(0.0, 0.0, 0.0);
  for (int j = 1; j <= n; ++j)
    for (int l = 0; l < 6 * j; ++l) {
      const double angle = 2.0 * pi * l / (6.0 * j), radius = double(j) / n;
      m.positions.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.0);
    }
  // Vertex l of ring j (l taken mod 6j); ring j starts after 1 + 3 j (j - 1) vertices.
  auto id = [](int j, int l) { return j == 0 ? Index(0) : Index(1 + 3 * j * (j - 1) + l % (6 * j)); };
  m.triangles.reserve(std::size_t(6) * n * n);
  for (int sector = 0; sector < 6; ++sector)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l <= j; ++l) {
        // Point l of ring j within this sector is ring index sector*j + l.
        const int inner = sector * j + l, outer = sector * (j + 1) + l;
        m.triangles.push_back({id(j, inner), id(j + 1, outer), id(j + 1, outer + 1)});
        if (l < j) m.triangles.push_back({id(j, inner), id(j + 1, outer + 1), id(j, inner + 1)});
      }
  return m;
}

TriangleMesh make_annulus(long target_faces, double inner_radius) {
  // A lattice in log-polar coordinates w = log(radius) + i angle, mapped by exp: the map is
  // conformal, so equilateral lattice triangles stay near-equilateral, and both boundaries are
  // rows of the lattice, hence exact circles.
  const double pi = std::numbers::pi;
  const double depth = -std::log(inner_radius);  // extent in log(radius)
  // 2 columns bands faces with band height sqrt(3)/2 of the column spacing 2 pi / columns.
  const double aspect = std::sqrt(3.0) * pi / depth;  // columns per band for equilateral
  const int bands = std::max(1, int(std::lround(std::sqrt(double(target_faces) / (2.0 * aspect)))));
  const int columns = std::max(3, int(std::lround(double(target_faces) / (2.0 * bands))));

  TriangleMesh m;
  m.positions.reserve(std::size_t(bands + 1) * columns);
  for (int j = 0; j <= bands; ++j) {
    // Row 0 is the outer circle; going inwards keeps lattice order counter-clockwise in the plane.
    const double radius = std::exp(-depth * j / bands);
    for (int i = 0; i < columns; ++i) {
      const double angle = 2.0 * pi * (i + 0.5 * (j % 2)) / columns;
      m.positions.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.0);
    }
  }
  m.triangles = lattice_triangles(columns, bands + 1, false);
  return m;
}

}  // namespace erlangen::generate
