#include "surface_kinds.hpp"

#include <cassert>
#include <cstdint>
#include <unordered_map>

namespace erlangen::generate {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

}  // namespace

TriangleMesh subdivide_edges(const TriangleMesh& coarse, int n) {
  assert(n >= 1);
  if (n == 1) return coarse;
  TriangleMesh fine;
  fine.positions = coarse.positions;

  // Interior points of each coarse edge, stored from its smaller to its larger end vertex.
  std::unordered_map<std::uint64_t, Index> edge_start;
  edge_start.reserve(coarse.triangles.size() * 2);
  for (const Triangle& t : coarse.triangles) {
    for (int e = 0; e < 3; ++e) {
      const Index a = std::min(t[e], t[(e + 1) % 3]), b = std::max(t[e], t[(e + 1) % 3]);
      if (!edge_start.try_emplace(edge_key(a, b), Index(fine.positions.size())).second) continue;
      const Vec3 pa = coarse.positions[a], pb = coarse.positions[b];
      for (int s = 1; s < n; ++s) fine.positions.push_back(pa + (pb - pa) * (double(s) / n));
    }
  }
  // The s-th of the n-1 points from a towards b.
  auto edge_point = [&](Index a, Index b, int s) {
    const Index start = edge_start.at(edge_key(a, b));
    return a < b ? start + s - 1 : start + (n - s) - 1;
  };

  const std::size_t per_face = std::size_t(n + 1) * (n + 2) / 2;
  std::vector<Index> grid(per_face);
  // Lattice point (i, j), i + j <= n, is corner0 + i/n (corner1 - corner0) + j/n (corner2 - corner0).
  auto at = [&](int i, int j) -> Index& { return grid[std::size_t(j) * (n + 1) - std::size_t(j) * (j - 1) / 2 + i]; };
  fine.triangles.reserve(coarse.triangles.size() * std::size_t(n) * n);
  for (const Triangle& t : coarse.triangles) {
    const Vec3 p0 = coarse.positions[t[0]], p1 = coarse.positions[t[1]], p2 = coarse.positions[t[2]];
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i + j <= n; ++i) {
        const int k = n - i - j;
        Index v;
        if (i == 0 && j == 0) v = t[0];
        else if (i == n) v = t[1];
        else if (j == n) v = t[2];
        else if (j == 0) v = edge_point(t[0], t[1], i);
        else if (k == 0) v = edge_point(t[1], t[2], j);
        else if (i == 0) v = edge_point(t[2], t[0], n - j);
        else {
          v = Index(fine.positions.size());
          fine.positions.push_back(p0 + (p1 - p0) * (double(i) / n) + (p2 - p0) * (double(j) / n));
        }
        at(i, j) = v;
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j < n; ++i) {
        fine.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < n) fine.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return fine;
}

std::vector<Triangle> lattice_triangles(int columns, int rows, bool periodic_rows) {
  assert(columns >= 3 && rows >= 2 && (!periodic_rows || rows % 2 == 0));
  std::vector<Triangle> triangles;
  const int bands = periodic_rows ? rows : rows - 1;
  triangles.reserve(std::size_t(2) * columns * bands);
  auto id = [&](int i, int j) { return Index((j % rows) * columns + (i % columns)); };
  for (int j = 0; j < bands; ++j) {
    for (int i = 0; i < columns; ++i) {
      if (j % 2 == 0) {  // row j+1 is shifted right: its vertex i sits between i and i+1 below
        triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {  // row j is the shifted one
        triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  return triangles;
}

}  // namespace erlangen::generate
