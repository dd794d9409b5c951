// Closed surface of genus g: a chain of g tori blended by a smooth minimum, meshed coarsely by
// CGAL and then refined linearly (edge n-section plus Newton projection onto the surface), so a
// few million faces cost seconds rather than a global remeshing.
#include "implicit_surface_mesher.hpp"
#include "surface_kinds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace erlangen::generate {

namespace {

// Tori in the xy plane with centres on the x axis. A spacing of 2R makes consecutive core
// circles touch, so the tubes overlap in one lens around the touching point: the union is
// connected and has exactly g handles (overlapping cores would close an extra loop).
struct ToriChain {
  int genus = 2;
  double major = 1.0, minor = 0.4;
  double blend = 0.2;  // smooth-min radius, r/2: junctions round off without closing the holes
  double spacing() const { return 2.0 * major; }
  double centre_x(int k) const { return (k - 0.5 * (genus - 1)) * spacing(); }
};

struct ValueGradient {
  double value;
  Vec3 gradient;
};

// Signed distance to one torus and its gradient.
ValueGradient torus_distance(const ToriChain& chain, int k, const Vec3& p) {
  const Vec3 q(p.x() - chain.centre_x(k), p.y(), p.z());
  const double rho = std::max(std::hypot(q.x(), q.y()), 1e-300);
  const double a = rho - chain.major;
  const double d = std::max(std::hypot(a, q.z()), 1e-300);
  return {d - chain.minor, Vec3(a / d * q.x() / rho, a / d * q.y() / rho, q.z() / d)};
}

// Polynomial smooth minimum: min(a, b) - k h^2 / 4 with h = max(k - |a - b|, 0) / k. Its
// gradient is a convex combination of the two gradients, weights (1 - h/2, h/2).
ValueGradient smooth_min(const ValueGradient& a, const ValueGradient& b, double k) {
  const bool a_lower = a.value <= b.value;
  const ValueGradient& lo = a_lower ? a : b;
  const ValueGradient& hi = a_lower ? b : a;
  const double h = std::max(k - (hi.value - lo.value), 0.0) / k;
  return {lo.value - k * h * h / 4.0, (1.0 - h / 2.0) * lo.gradient + (h / 2.0) * hi.gradient};
}

ValueGradient evaluate(const ToriChain& chain, const Vec3& p) {
  ValueGradient result = torus_distance(chain, 0, p);
  for (int k = 1; k < chain.genus; ++k) result = smooth_min(result, torus_distance(chain, k, p), chain.blend);
  return result;
}

// Newton steps along the gradient onto the zero set; starting points are within a small
// fraction of an edge of it, so a few steps reach rounding level.
void project(const ToriChain& chain, Vec3& p) {
  for (int iteration = 0; iteration < 10; ++iteration) {
    const ValueGradient f = evaluate(chain, p);
    if (std::abs(f.value) < 1e-13) return;
    p -= f.value / f.gradient.squaredNorm() * f.gradient;
  }
}

std::uint64_t edge_key(Index a, Index b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

// Orients a closed mesh consistently (flipping triangles across edges met in the same
// direction) and outward (positive signed volume); checks that it is a closed, connected,
// orientable 2-manifold of Euler characteristic 2 - 2 genus.
void orient_and_check(TriangleMesh& mesh, int genus) {
  const std::size_t T = mesh.triangles.size();
  std::unordered_map<std::uint64_t, std::vector<Index>> edge_faces;  // undirected edge -> faces
  edge_faces.reserve(T * 2);
  for (std::size_t t = 0; t < T; ++t)
    for (int e = 0; e < 3; ++e) {
      const Index a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      edge_faces[edge_key(std::min(a, b), std::max(a, b))].push_back(Index(t));
    }
  for (const auto& [key, faces] : edge_faces)
    if (faces.size() != 2)
      throw std::runtime_error("genus-" + std::to_string(genus) + " surface: coarse mesh has an edge with " +
                               std::to_string(faces.size()) + " faces (not a closed manifold)");

  auto has_directed = [&](Index t, Index a, Index b) {
    const Triangle& tri = mesh.triangles[t];
    for (int e = 0; e < 3; ++e)
      if (tri[e] == a && tri[(e + 1) % 3] == b) return true;
    return false;
  };
  std::vector<char> visited(T, 0);
  std::vector<Index> stack{0};
  visited[0] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const Index t = stack.back();
    stack.pop_back();
    for (int e = 0; e < 3; ++e) {
      const Index a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      const auto& faces = edge_faces.at(edge_key(std::min(a, b), std::max(a, b)));
      const Index other = faces[0] == t ? faces[1] : faces[0];
      const bool same_direction = has_directed(other, a, b);
      if (visited[other]) {
        if (same_direction)
          throw std::runtime_error("genus-" + std::to_string(genus) + " surface: coarse mesh is not orientable");
        continue;
      }
      if (same_direction) std::swap(mesh.triangles[other][1], mesh.triangles[other][2]);
      visited[other] = 1;
      ++reached;
      stack.push_back(other);
    }
  }
  if (reached != T)
    throw std::runtime_error("genus-" + std::to_string(genus) + " surface: coarse mesh has several components");

  const long euler = long(mesh.positions.size()) - long(edge_faces.size()) + long(T);
  if (euler != 2 - 2 * genus)
    throw std::runtime_error("genus-" + std::to_string(genus) + " surface: coarse mesh has Euler characteristic " +
                             std::to_string(euler) + ", expected " + std::to_string(2 - 2 * genus));

  double volume = 0;
  for (const Triangle& t : mesh.triangles)
    volume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]]));
  if (volume < 0)
    for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace

TriangleMesh make_genus_surface(long target_faces, int genus) {
  const ToriChain chain{genus};

  // Final count = coarse count * n^2. The coarse mesh needs ~1500 faces per handle to resolve
  // the tubes and junctions well; n is the largest refinement that keeps at least that, and
  // the coarse facet size is adjusted until coarse * n^2 is within 3% of the target.
  const double coarse_preferred = 800.0 * (genus + 1);
  const int n = std::max(1, int(std::lround(std::sqrt(double(target_faces) / coarse_preferred))));
  const double coarse_wanted = double(target_faces) / (double(n) * n);

  ImplicitSurface surface;
  surface.value = [chain](const Vec3& p) { return evaluate(chain, p).value; };
  const int middle = (genus - 1) / 2;
  surface.center = Vec3(chain.centre_x(middle), chain.major, 0.0);  // on a core circle: inside
  const double half_x = chain.centre_x(genus - 1) + chain.major + chain.minor;
  const double half_y = chain.major + chain.minor;
  surface.bounding_radius =
      Vec3(half_x + std::abs(surface.center.x()), half_y + surface.center.y(), chain.minor).norm() + 0.1;
  for (int k = 0; k < genus; ++k) {
    surface.seeds.emplace_back(chain.centre_x(k), chain.major, 0.0);
    surface.seeds.emplace_back(chain.centre_x(k), -chain.major, 0.0);
  }

  // Area ~ g * 4 pi^2 R r less the overlaps; CGAL's facets average ~0.6 s^2 for circumradius
  // bound s. Only the starting guess depends on these constants.
  const double area = 0.9 * genus * 4.0 * std::numbers::pi * std::numbers::pi * chain.major * chain.minor;
  double facet_size = std::sqrt(area / (0.6 * coarse_wanted));
  // With a 30 degree angle bound the mesher needs ~190 facets per handle however large the
  // facets may be (the bound, not the size, then drives refinement), so coarse meshes of genus
  // 6-8 near 1000 faces would come out 20-50% too large. When the count stops falling while
  // still above the target, the bound drops to 25 degrees, which reaches ~130 per handle.
  double min_angle = 30.0;
  TriangleMesh best;
  double best_error = 1e300, previous = 0;
  for (int attempt = 0; attempt < 14; ++attempt) {
    TriangleMesh coarse = mesh_implicit_surface(surface, facet_size, min_angle);
    const double got = double(coarse.triangles.size());
    const double error = std::abs(got - coarse_wanted) / coarse_wanted;
    if (error < best_error) {
      best_error = error;
      best = std::move(coarse);
    }
    if (best_error <= 0.03) break;
    if (got > coarse_wanted && previous > 0 && got > 0.98 * previous && min_angle > 25.0) {
      min_angle = 25.0;
      previous = 0;
      continue;
    }
    previous = got;
    facet_size *= std::sqrt(got / coarse_wanted);
  }

  for (Vec3& p : best.positions) project(chain, p);
  orient_and_check(best, genus);
  TriangleMesh fine = subdivide_edges(best, n);
  for (std::size_t v = best.positions.size(); v < fine.positions.size(); ++v) project(chain, fine.positions[v]);
  return fine;
}

}  // namespace erlangen::generate
