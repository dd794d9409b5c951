// Small meshes built by hand for unit tests, independent of the library's generator.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <cmath>
#include <numbers>

namespace erlangen::test {

// One polygon per triangle, no line numbers (as a binary file would give).
inline void number_faces(PolygonSoup& soup) {
  soup.triangle_polygon.clear();
  soup.triangle_line.assign(soup.triangles.size(), 0);
  for (Index t = 0; t < Index(soup.triangles.size()); ++t) soup.triangle_polygon.push_back(t);
  soup.polygon_count = Index(soup.triangles.size());
}

// A torus of revolution sampled on an n x m grid, each quad split in two, outward oriented.
inline PolygonSoup grid_torus(int n, int m, double R = 1.0, double r = 0.4) {
  PolygonSoup soup;
  soup.source = "grid_torus";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      soup.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                  r * std::sin(v));
    }
  auto id = [&](int i, int j) { return Index(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  number_faces(soup);
  return soup;
}

// The planar square [0,1]^2 on an n x n grid: a disk with one boundary loop.
inline PolygonSoup grid_square(int n) {
  PolygonSoup soup;
  soup.source = "grid_square";
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) soup.positions.emplace_back(double(i) / n, double(j) / n, 0.0);
  auto id = [&](int i, int j) { return Index(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  number_faces(soup);
  return soup;
}

inline PolygonSoup octahedron() {
  PolygonSoup soup;
  soup.source = "octahedron";
  soup.positions = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  soup.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (Index t = 0; t < 8; ++t) {
    soup.triangle_polygon.push_back(t);
    soup.triangle_line.push_back(t + 1);
  }
  soup.polygon_count = 8;
  return soup;
}

// Splits every `stride`-th triangle (a, b, c) at a point near the midpoint of ab pulled the
// fraction `pull` toward c: a degree-3 vertex, a sliver (a, b, m) with an angle near pi at m, and
// the neighbour across ab left with a non-Delaunay edge.
inline PolygonSoup with_slivers(PolygonSoup soup, int stride, double pull) {
  std::vector<Triangle> triangles;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const Triangle& tri = soup.triangles[t];
    if (t % stride != 0) {
      triangles.push_back(tri);
      continue;
    }
    const Vec3 a = soup.positions[tri[0]], b = soup.positions[tri[1]], c = soup.positions[tri[2]];
    const Index m = Index(soup.positions.size());
    soup.positions.push_back(0.5 * (a + b) + pull * (c - 0.5 * (a + b)));
    triangles.push_back({tri[0], tri[1], m});
    triangles.push_back({tri[1], tri[2], m});
    triangles.push_back({tri[2], tri[0], m});
  }
  soup.triangles = std::move(triangles);
  test::number_faces(soup);
  return soup;
}

}  // namespace erlangen::test
