// Pair of pants: the n-sected icosphere with three round holes.
//
// Each hole is centred at an icosahedron vertex c (valence 5), where the lattice rings at graph
// distance j are pentagons of 5j vertices. The faces inside ring k are removed; ring k is moved
// onto a circle at equal angles, and rings k..K blend from that circular placement back to the
// original one, so the pentagon-to-circle distortion is spread over K - k rings. Three vertices
// pairwise 116.6 degrees apart have disjoint stars, and K < n keeps each blend inside its star.
#include "surface_kinds.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace erlangen::generate {

namespace {

struct PantsResolution {
  int n = 1;  // icosahedron edge n-section
  int k = 1;  // hole: ring k is the boundary
  long faces() const { return 20L * n * n - 15L * k * k; }
};

// (n, k) with hole ring k between 0.3 n and 0.5 n whose face count is closest to the target,
// preferring k near 0.4 n (holes of ~24 degrees angular radius).
PantsResolution choose_resolution(long target) {
  PantsResolution best{};
  double best_error = 1e300, best_shape = 1e300;
  const int centre = std::max(3, int(std::sqrt(double(target) / 17.6)));
  for (int n = std::max(3, centre - 4); n <= centre + 4; ++n)
    for (int k = std::max(1, int(std::ceil(0.3 * n))); k <= int(0.5 * n) && k + 2 <= n; ++k) {
      const PantsResolution r{n, k};
      const double error = std::abs(double(r.faces() - target)) / double(target);
      const double shape = std::abs(double(k) / n - 0.4);
      if (error < best_error - 1e-12 || (error < best_error + 1e-12 && shape < best_shape)) {
        best = r;
        best_error = error;
        best_shape = shape;
      }
    }
  return best;
}

// Neighbour lists of every vertex (compressed rows).
struct Adjacency {
  std::vector<Index> offset, neighbours;
};

Adjacency vertex_adjacency(const TriangleMesh& m) {
  Adjacency adj;
  adj.offset.assign(m.positions.size() + 1, 0);
  for (const Triangle& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++adj.offset[t[e] + 1];  // closed mesh: degree = incident faces
  for (std::size_t v = 0; v < m.positions.size(); ++v) adj.offset[v + 1] += adj.offset[v];
  adj.neighbours.resize(adj.offset.back());
  std::vector<Index> fill(adj.offset.begin(), adj.offset.end() - 1);
  for (const Triangle& t : m.triangles)
    for (int e = 0; e < 3; ++e) adj.neighbours[fill[t[e]]++] = t[(e + 1) % 3];  // each edge once per side
  return adj;
}

// Graph distance from `source`, for vertices within `radius` (others stay -1).
std::vector<std::vector<Index>> rings_around(const Adjacency& adj, Index source, int radius,
                                             std::vector<int>& distance) {
  std::vector<std::vector<Index>> rings{{source}};
  distance[source] = 0;
  for (int j = 1; j <= radius; ++j) {
    rings.emplace_back();
    for (Index v : rings[j - 1])
      for (Index i = adj.offset[v]; i < adj.offset[v + 1]; ++i) {
        const Index w = adj.neighbours[i];
        if (distance[w] < 0) {
          distance[w] = j;
          rings[j].push_back(w);
        }
      }
  }
  return rings;
}

}  // namespace

TriangleMesh make_pants(long target_faces) {
  const PantsResolution res = choose_resolution(target_faces);
  const int n = res.n, k = res.k, K = std::min(n - 1, 2 * k);
  TriangleMesh sphere = icosphere(n);

  // Icosahedron vertices 0, 2, 9 (see sphere.cpp): (-1, phi, 0), (-1, -phi, 0), (phi, 0, 1),
  // pairwise dot 1 - phi^2 = -phi, i.e. 116.6 degrees apart. Each gets an adjacent icosahedron
  // vertex, which fixes azimuth 0 on a pentagon corner.
  const Index centres[3] = {0, 2, 9};
  const Index neighbour_of[3] = {11, 11, 1};
  const Adjacency adj = vertex_adjacency(sphere);
  std::vector<int> distance(sphere.positions.size(), -1);
  const double pi = std::numbers::pi;

  for (int h = 0; h < 3; ++h) {
    const Vec3 c = sphere.positions[centres[h]];
    const std::vector<std::vector<Index>> rings = rings_around(adj, centres[h], K, distance);
    // Tangent frame at c; azimuth 0 towards the icosahedron neighbour, i.e. a pentagon corner.
    const Vec3 towards = sphere.positions[neighbour_of[h]];
    const Vec3 e1 = (towards - towards.dot(c) * c).normalized();
    const Vec3 e2 = c.cross(e1);
    auto azimuth = [&](const Vec3& p) {
      const double a = std::atan2(p.dot(e2), p.dot(e1));
      return a < -1e-9 ? a + 2 * pi : std::max(a, 0.0);
    };
    for (int j = k; j <= K; ++j) {
      std::vector<Index> ring = rings[j];
      assert(ring.size() == std::size_t(5 * j));
      std::sort(ring.begin(), ring.end(),
                [&](Index a, Index b) { return azimuth(sphere.positions[a]) < azimuth(sphere.positions[b]); });
      double mean_angle = 0;  // geodesic radius of the ring
      for (Index v : ring) mean_angle += std::acos(std::clamp(sphere.positions[v].dot(c), -1.0, 1.0));
      mean_angle /= double(ring.size());
      // Weight of the circular placement: 1 on the boundary ring, 0 on ring K.
      const double w = double(K - j) / double(K - k);
      for (std::size_t l = 0; l < ring.size(); ++l) {
        const double a = 2 * pi * double(l) / double(ring.size());
        const Vec3 round = std::cos(mean_angle) * c + std::sin(mean_angle) * (std::cos(a) * e1 + std::sin(a) * e2);
        Vec3& p = sphere.positions[ring[l]];
        p = ((1 - w) * p + w * round).normalized();
      }
    }
  }

  // Drop the faces inside the holes (all corners within ring k) and the vertices only they used.
  TriangleMesh pants;
  std::vector<Index> new_index(sphere.positions.size(), kInvalidIndex);
  auto inside = [&](Index v) { return distance[v] >= 0 && distance[v] <= k; };
  for (const Triangle& t : sphere.triangles) {
    if (inside(t[0]) && inside(t[1]) && inside(t[2])) continue;
    Triangle u;
    for (int e = 0; e < 3; ++e) {
      Index& id = new_index[t[e]];
      if (id == kInvalidIndex) {
        id = Index(pants.positions.size());
        pants.positions.push_back(sphere.positions[t[e]]);
      }
      u[e] = id;
    }
    pants.triangles.push_back(u);
  }
  return pants;
}

}  // namespace erlangen::generate
