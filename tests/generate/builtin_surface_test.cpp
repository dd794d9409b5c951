#include "erlangen/generate/builtin_surface.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace erlangen {
namespace {

constexpr double kPi = std::numbers::pi;

// Topology and geometry of a triangle soup, computed here independently of the generator.
struct SoupStats {
  long vertices = 0, edges = 0, faces = 0;
  long euler = 0;
  int boundary_loops = 0;
  int components = 0;
  bool manifold_edges = true;     // every edge in 1 or 2 triangles
  bool consistent = true;         // interior edges traversed in opposite directions
  bool manifold_boundary = true;  // each boundary vertex starts exactly one boundary edge
  bool all_referenced = true;
  double min_angle_deg = 180;
  double min_area = 1e300;
  double area = 0;
  double signed_volume = 0;
};

SoupStats analyse(const PolygonSoup& soup) {
  SoupStats s;
  s.vertices = long(soup.positions.size());
  s.faces = long(soup.triangles.size());
  auto key = [](Index a, Index b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  std::map<std::uint64_t, int> directed;  // directed edge -> uses
  std::vector<char> referenced(soup.positions.size(), 0);
  for (const Triangle& t : soup.triangles) {
    for (int e = 0; e < 3; ++e) {
      ++directed[key(t[e], t[(e + 1) % 3])];
      referenced[t[e]] = 1;
    }
    const Vec3 &a = soup.positions[t[0]], &b = soup.positions[t[1]], &c = soup.positions[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    s.area += area;
    s.min_area = std::min(s.min_area, area);
    s.signed_volume += a.dot(b.cross(c)) / 6.0;
    const Vec3 p[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
      const double angle = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi;
      s.min_angle_deg = std::min(s.min_angle_deg, angle);
    }
  }
  s.all_referenced = std::all_of(referenced.begin(), referenced.end(), [](char r) { return r != 0; });

  std::map<Index, std::vector<Index>> boundary_next;  // boundary edge a -> b
  for (const auto& [k, uses] : directed) {
    const Index a = Index(k >> 32), b = Index(k & 0xffffffffu);
    if (uses > 1) s.consistent = false;  // same direction twice
    const auto reverse = directed.find(key(b, a));
    const int reverse_uses = reverse == directed.end() ? 0 : reverse->second;
    if (uses + reverse_uses > 2) s.manifold_edges = false;
    if (a < b || reverse_uses == 0) ++s.edges;
    if (reverse_uses == 0) boundary_next[a].push_back(b);
  }
  s.euler = s.vertices - s.edges + s.faces;

  std::map<Index, Index> next;
  for (const auto& [a, bs] : boundary_next) {
    if (bs.size() != 1) s.manifold_boundary = false;
    next[a] = bs.front();
  }
  while (!next.empty()) {
    Index v = next.begin()->first;
    ++s.boundary_loops;
    while (true) {
      const auto it = next.find(v);
      if (it == next.end()) break;
      v = it->second;
      next.erase(it);
    }
  }

  // Components through shared vertices (union-find).
  std::vector<Index> parent(soup.positions.size());
  std::iota(parent.begin(), parent.end(), Index(0));
  auto find = [&](Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Triangle& t : soup.triangles)
    for (int e = 1; e < 3; ++e) parent[find(t[e])] = find(t[0]);
  for (std::size_t v = 0; v < parent.size(); ++v)
    if (referenced[v] && find(Index(v)) == Index(v)) ++s.components;
  return s;
}

SurfaceOptions options(SurfaceKind kind, long faces) {
  SurfaceOptions o;
  o.kind = kind;
  o.target_faces = faces;
  return o;
}

// The checks every generated surface must pass; returns the stats for kind-specific checks.
SoupStats expect_good_surface(const SurfaceOptions& o, long euler, int boundary_loops) {
  const PolygonSoup soup = generate_surface(o);
  const SoupStats s = analyse(soup);
  const std::string what = soup.source;
  EXPECT_EQ(s.euler, euler) << what;
  EXPECT_EQ(s.boundary_loops, boundary_loops) << what;
  EXPECT_EQ(s.components, 1) << what;
  EXPECT_TRUE(s.manifold_edges) << what;
  EXPECT_TRUE(s.consistent) << what;
  EXPECT_TRUE(s.manifold_boundary) << what;
  EXPECT_TRUE(s.all_referenced) << what;
  EXPECT_GT(s.min_area, 0.0) << what;
  EXPECT_GE(s.min_angle_deg, 20.0) << what;
  EXPECT_NEAR(double(s.faces), double(o.target_faces), 0.1 * double(o.target_faces)) << what;
  EXPECT_EQ(soup.polygon_count, Index(s.faces)) << what;
  EXPECT_EQ(soup.triangle_polygon.size(), soup.triangles.size()) << what;
  std::vector<Index> iota(soup.triangles.size());
  std::iota(iota.begin(), iota.end(), Index(0));
  EXPECT_EQ(soup.triangle_polygon, iota) << what;
  EXPECT_TRUE(std::all_of(soup.triangle_line.begin(), soup.triangle_line.end(), [](long l) { return l == 0; }));
  EXPECT_EQ(soup.triangle_line.size(), soup.triangles.size());
  EXPECT_NE(what.find("built-in"), std::string::npos);
  EXPECT_NE(what.find(std::to_string(s.faces) + " faces"), std::string::npos) << what;
  if (boundary_loops == 0) EXPECT_GT(s.signed_volume, 0.0) << what;
  return s;
}

TEST(BuiltinSurface, KindNamesRoundTrip) {
  for (const char* name : {"sphere", "torus", "genus", "disk", "annulus", "pants"})
    EXPECT_EQ(surface_kind_name(surface_kind_from_name(name)), name);
  EXPECT_THROW(surface_kind_from_name("cube"), std::invalid_argument);
  EXPECT_THROW(surface_kind_from_name(""), std::invalid_argument);
}

void expect_invalid(const SurfaceOptions& o, const std::string& mentions) {
  try {
    generate_surface(o);
    ADD_FAILURE() << "no exception; expected one mentioning " << mentions;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
  }
}

TEST(BuiltinSurface, RejectsOptionsOutOfRange) {
  SurfaceOptions o = options(SurfaceKind::Genus, 1000);
  o.genus = 1;
  expect_invalid(o, "genus");
  o.genus = 9;
  expect_invalid(o, "2..8");
  expect_invalid(options(SurfaceKind::Sphere, 99), "target_faces");
  expect_invalid(options(SurfaceKind::Sphere, 50'000'001), "target_faces");
  SurfaceOptions t = options(SurfaceKind::Torus, 1000);
  t.minor_radius = 1.0;
  expect_invalid(t, "minor_radius");
  t.minor_radius = 0.0;
  expect_invalid(t, "minor_radius");
  SurfaceOptions a = options(SurfaceKind::Annulus, 1000);
  a.inner_radius = 1.0;
  expect_invalid(a, "inner_radius");
  a.inner_radius = 0.0;
  expect_invalid(a, "inner_radius");
}

TEST(BuiltinSurface, SphereIsUnitAndClosed) {
  const PolygonSoup soup = generate_surface(options(SurfaceKind::Sphere, 10000));
  for (const Vec3& p : soup.positions) ASSERT_NEAR(p.norm(), 1.0, 1e-12);
  const SoupStats s = expect_good_surface(options(SurfaceKind::Sphere, 10000), 2, 0);
  EXPECT_NEAR(s.area, 4 * kPi, 0.01 * 4 * kPi);
}

TEST(BuiltinSurface, SphereFaceCountsAtSmallTargets) {
  // Where icosahedral counts 20 n^2 are far apart (980, 1280, 1620, 2000).
  for (long target : {1000L, 1130L, 1450L, 1800L, 2200L})
    expect_good_surface(options(SurfaceKind::Sphere, target), 2, 0);
}

TEST(BuiltinSurface, TorusAreaAndTopology) {
  for (auto [R, r] : {std::pair{1.0, 0.4}, std::pair{2.0, 0.5}, std::pair{1.0, 0.8}}) {
    SurfaceOptions o = options(SurfaceKind::Torus, 10000);
    o.major_radius = R;
    o.minor_radius = r;
    const SoupStats s = expect_good_surface(o, 0, 0);
    EXPECT_NEAR(s.area, 4 * kPi * kPi * R * r, 0.01 * 4 * kPi * kPi * R * r);
  }
  expect_good_surface(options(SurfaceKind::Torus, 1000), 0, 0);
}

TEST(BuiltinSurface, GenusSurfacesHaveTheRightEulerCharacteristic) {
  for (int g = 2; g <= 8; ++g) {
    SurfaceOptions o = options(SurfaceKind::Genus, std::min(20000L, 2500L * g));
    o.genus = g;
    expect_good_surface(o, 2 - 2 * g, 0);
  }
}

// 1000 faces is the smallest size the generator promises for every genus; for g >= 6 the coarse
// mesher must relax its angle bound to get there, and the quality checks still apply.
TEST(BuiltinSurface, GenusSurfacesFromOneThousandFaces) {
  for (int g = 2; g <= 8; ++g) {
    SurfaceOptions o = options(SurfaceKind::Genus, 1000);
    o.genus = g;
    const SoupStats s = expect_good_surface(o, 2 - 2 * g, 0);
    EXPECT_NEAR(double(s.faces), 1000.0, 50.0) << "genus " << g;
  }
}

TEST(BuiltinSurface, GenusTwoRefinedTo200kFaces) { expect_good_surface(options(SurfaceKind::Genus, 200000), -2, 0); }

TEST(BuiltinSurface, LatticeKindsAreDeterministic) {
  for (SurfaceKind kind :
       {SurfaceKind::Sphere, SurfaceKind::Torus, SurfaceKind::Disk, SurfaceKind::Annulus, SurfaceKind::Pants}) {
    const PolygonSoup a = generate_surface(options(kind, 5000));
    const PolygonSoup b = generate_surface(options(kind, 5000));
    EXPECT_EQ(a.triangles, b.triangles) << a.source;
    EXPECT_EQ(a.positions, b.positions) << a.source;
  }
}

// The genus kind comes from CGAL's surface mesher, whose refinement queue would order cells by
// address: the same call then gave another mesh after other allocations (and in the sanitizer
// build). Between the two calls here the heap is disturbed on purpose, blocks of many sizes
// kept alive, so a comparison by address would see a different layout.
TEST(BuiltinSurface, GenusKindIsDeterministicWhateverTheHeap) {
  for (int g : {2, 3}) {
    SurfaceOptions o = options(SurfaceKind::Genus, 3000);
    o.genus = g;
    const PolygonSoup a = generate_surface(o);
    std::vector<std::vector<char>> clutter;
    for (int k = 0; k < 2000; ++k) clutter.emplace_back(std::size_t(16 + (k * 7919) % 5000));
    for (std::size_t k = 0; k < clutter.size(); k += 3) clutter[k] = {};
    const PolygonSoup b = generate_surface(o);
    EXPECT_EQ(a.triangles, b.triangles) << a.source;
    EXPECT_EQ(a.positions, b.positions) << a.source;
  }
}

// Planar kinds: z = 0 and every triangle counter-clockwise seen from +z.
void expect_planar_up(const PolygonSoup& soup) {
  for (const Vec3& p : soup.positions) ASSERT_EQ(p.z(), 0.0);
  for (const Triangle& t : soup.triangles) {
    const Vec3 &a = soup.positions[t[0]], &b = soup.positions[t[1]], &c = soup.positions[t[2]];
    ASSERT_GT((b - a).cross(c - a).z(), 0.0);
  }
}

TEST(BuiltinSurface, DiskAreaAndBoundary) {
  const SurfaceOptions o = options(SurfaceKind::Disk, 10000);
  const SoupStats s = expect_good_surface(o, 1, 1);
  EXPECT_NEAR(s.area, kPi, 0.01 * kPi);
  expect_planar_up(generate_surface(o));
  for (const Vec3& p : generate_surface(o).positions) ASSERT_LE(p.norm(), 1.0 + 1e-12);
  expect_good_surface(options(SurfaceKind::Disk, 1000), 1, 1);
}

TEST(BuiltinSurface, AnnulusAreaAndBoundaries) {
  for (double inner : {0.4, 0.1, 0.8}) {
    SurfaceOptions o = options(SurfaceKind::Annulus, 10000);
    o.inner_radius = inner;
    const SoupStats s = expect_good_surface(o, 0, 2);
    EXPECT_NEAR(s.area, kPi * (1 - inner * inner), 0.01 * kPi * (1 - inner * inner));
    expect_planar_up(generate_surface(o));
  }
  expect_good_surface(options(SurfaceKind::Annulus, 1000), 0, 2);
}

TEST(BuiltinSurface, PantsHaveThreeBoundaryLoops) {
  for (long target : {1000L, 10000L, 20000L}) {
    const SurfaceOptions o = options(SurfaceKind::Pants, target);
    expect_good_surface(o, -1, 3);
    // On the unit sphere with outward normals.
    const PolygonSoup soup = generate_surface(o);
    for (const Triangle& t : soup.triangles) {
      const Vec3 &a = soup.positions[t[0]], &b = soup.positions[t[1]], &c = soup.positions[t[2]];
      ASSERT_GT((b - a).cross(c - a).dot(a + b + c), 0.0);
    }
    for (const Vec3& p : soup.positions) ASSERT_NEAR(p.norm(), 1.0, 1e-12);
  }
}

TEST(BuiltinSurface, AllKindsAtTheSmallestUsualTarget) {
  for (SurfaceKind kind :
       {SurfaceKind::Sphere, SurfaceKind::Torus, SurfaceKind::Disk, SurfaceKind::Annulus, SurfaceKind::Pants}) {
    const PolygonSoup soup = generate_surface(options(kind, 1000));
    EXPECT_NEAR(double(soup.triangles.size()), 1000.0, 100.0) << soup.source;
  }
}

}  // namespace
}  // namespace erlangen
