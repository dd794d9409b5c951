// Canonical basis and fundamental domain, checked by the independent routines of basis_check.hpp
// (intersection numbers from the cyclic order at shared vertices, the cut's Euler characteristic,
// boundary and word) on built-in surfaces of genus 1..8, doubles of surfaces with boundary, and
// the closed real meshes of ../shared/data/meshes.
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/topology/basis_check.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"
#include "erlangen/topology/homotopy_basis.hpp"
#include "../test_meshes.hpp"
#include "../test_support.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <set>
#include <limits>
#include <queue>
#include <sstream>

namespace erlangen {
namespace {

struct Input {
  HalfedgeMesh mesh;
  std::vector<Vec3> positions;
  EdgeData<double> lengths;
};

Input from_soup(const PolygonSoup& soup) {
  Surface s = build_surface(soup);
  Input in{std::move(s.mesh), std::move(s.positions), {}};
  in.lengths = edge_lengths_from_positions(in.mesh, in.positions);
  return in;
}

Input double_of(const PolygonSoup& soup) {
  const Input half = from_soup(soup);
  DoubleCover dc = double_cover(half.mesh);
  Input in{std::move(dc.mesh), {}, {}};
  for (Index v : dc.original_vertex) in.positions.push_back(half.positions[v]);
  in.lengths = edge_lengths_from_positions(in.mesh, in.positions);
  return in;
}

int genus_of(const HalfedgeMesh& mesh) { return (2 - mesh.euler_characteristic()) / 2; }

// Every check of the issue, each from a routine that does not reuse the construction.
void expect_canonical(const Input& in, const CanonicalBasis& basis) {
  const int g = genus_of(in.mesh);
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok) << basis.reason;
  ASSERT_EQ(basis.genus, g);
  ASSERT_EQ(int(basis.loops.size()), 2 * g);
  const HalfedgeMesh& m = basis.refined.mesh;
  m.check_invariants();
  EXPECT_EQ(m.euler_characteristic(), in.mesh.euler_characteristic());
  EXPECT_EQ(loop_system_defect(m, basis.loops, basis.base_vertex), "");

  for (int i = 0; i < 2 * g; ++i)
    for (int j = 0; j < 2 * g; ++j) {
      if (i == j) continue;
      int expected = 0;
      if (i % 2 == 0 && j == i + 1) expected = 1;   // <ai, bi> = 1
      if (j % 2 == 0 && i == j + 1) expected = -1;  // <bi, ai> = -1
      EXPECT_EQ(algebraic_intersection(m, basis.loops[i], basis.loops[j]), expected)
          << basis.names[i] << " . " << basis.names[j];
    }

  const CutReading reading = read_cut_along_loops(m, basis.loops, basis.names, basis.base_vertex);
  EXPECT_EQ(reading.euler_characteristic, 1);
  EXPECT_EQ(reading.component_count, 1);
  EXPECT_EQ(reading.boundary_loop_count, 1);
  EXPECT_EQ(reading.word_string, relation_string(g));

  const FundamentalDomain domain = fundamental_domain(basis);
  EXPECT_EQ(domain.disk.euler_characteristic(), 1);
  EXPECT_EQ(domain.disk.boundary_loop_count(), 1);
  EXPECT_EQ(boundary_word(domain), relation_string(g));
  ASSERT_EQ(int(domain.sides.size()), 4 * g);
  for (int k = 0; k < 4 * g; ++k) {
    const DomainSide& side = domain.sides[k];
    const DomainSide& partner = domain.sides[side.partner];
    EXPECT_EQ(partner.partner, k);
    EXPECT_EQ(partner.loop, side.loop);
    EXPECT_NE(partner.reversed, side.reversed);
    ASSERT_EQ(partner.halfedges.size(), side.halfedges.size());
    // The partner runs along the same surface edges in the opposite direction.
    const std::size_t L = side.halfedges.size();
    for (std::size_t j = 0; j < L; ++j)
      EXPECT_EQ(domain.surface_halfedge[side.halfedges[j]],
                HalfedgeMesh::twin(domain.surface_halfedge[partner.halfedges[L - 1 - j]]));
    EXPECT_EQ(domain.surface_vertex[domain.disk.tail(side.halfedges.front())], basis.base_vertex);
    // Consecutive sides meet: side k ends where side k+1 starts.
    const DomainSide& next = domain.sides[(k + 1) % (4 * g)];
    EXPECT_EQ(domain.disk.head(side.halfedges.back()), domain.disk.tail(next.halfedges.front()));
  }

  // The refinement keeps the input's flat metric: every refined edge length equals the distance
  // between its endpoints placed on the input by their barycentric coordinates.
  if (!in.positions.empty()) {
    const RefinedMesh& r = basis.refined;
    auto place = [&](Index v) {
      const SurfacePoint& p = r.input_point[v];
      const Triangle t = in.mesh.face_vertices(p.face);
      return Vec3(p.bary[0] * in.positions[t[0]] + p.bary[1] * in.positions[t[1]] + p.bary[2] * in.positions[t[2]]);
    };
    double worst = 0;
    for (Index e = 0; e < m.edge_count(); ++e) {
      const Index h = 2 * e;
      const double l = (place(m.head(h)) - place(m.tail(h))).norm();
      const double err = std::abs(l - r.lengths[e]) / std::max(r.lengths[e], 1e-300);
      if (err > 1e-6 && worst <= 1e-6) {
        const SurfacePoint& a = r.input_point[m.tail(h)];
        const SurfacePoint& b = r.input_point[m.head(h)];
        ADD_FAILURE() << "edge " << e << " length " << r.lengths[e] << " vs " << l << "; tail face " << a.face << " v "
                      << a.input_vertex << " he " << a.input_halfedge << " head face " << b.face << " v "
                      << b.input_vertex << " he " << b.input_halfedge;
      }
      worst = std::max(worst, err);
    }
    EXPECT_LT(worst, 1e-6);
    for (Index f = 0; f < m.face_count(); ++f) ASSERT_LT(r.input_face[f], in.mesh.face_count());
    for (Index v = 0; v < in.mesh.vertex_count(); ++v) EXPECT_EQ(r.input_point[v].input_vertex, v);
  }
}

void expect_homotopy_basis(const Input& in, const HomotopyBasis& hb) {
  ASSERT_EQ(hb.status, HomotopyBasisStatus::Ok) << hb.reason;
  const int g = genus_of(in.mesh);
  EXPECT_EQ(hb.genus, g);
  ASSERT_EQ(int(hb.loops.size()), 2 * g);
  Index tree = 0, cotree = 0;
  for (Index e = 0; e < in.mesh.edge_count(); ++e) tree += hb.tree_edge[e], cotree += hb.cotree_edge[e];
  EXPECT_EQ(tree, in.mesh.vertex_count() - 1);
  EXPECT_EQ(cotree, in.mesh.face_count() - 1);
  for (const SurfaceLoop& loop : hb.loops) {
    ASSERT_EQ(loop.vertices.size(), loop.halfedges.size() + 1);
    EXPECT_EQ(loop.vertices.front(), hb.base_vertex);
    EXPECT_EQ(loop.vertices.back(), hb.base_vertex);
    for (std::size_t k = 0; k < loop.halfedges.size(); ++k) {
      EXPECT_EQ(in.mesh.tail(loop.halfedges[k]), loop.vertices[k]);
      EXPECT_EQ(in.mesh.head(loop.halfedges[k]), loop.vertices[k + 1]);
    }
  }
}

void check_surface(const Input& in) {
  expect_homotopy_basis(in, homotopy_basis(in.mesh, in.lengths));
  expect_canonical(in, canonical_basis(in.mesh, in.lengths));
}

TEST(CanonicalBasis, GridTorusReadsABAinvBinv) {
  const Input in = from_soup(test::grid_torus(24, 12));
  const CanonicalBasis basis = canonical_basis(in.mesh, in.lengths);
  expect_canonical(in, basis);
  EXPECT_EQ(relation_string(1), "a1 b1 a1^-1 b1^-1");
  EXPECT_EQ(basis.names, (std::vector<std::string>{"a1", "b1"}));
}

TEST(CanonicalBasis, CoarseGridTorusNeedsRefinement) {
  // A 3 x 3 torus has no room for two disjoint loops without splits.
  const Input in = from_soup(test::grid_torus(3, 3));
  const CanonicalBasis basis = canonical_basis(in.mesh, in.lengths);
  expect_canonical(in, basis);
  EXPECT_GT(basis.refined.mesh.vertex_count(), in.mesh.vertex_count());
}

TEST(CanonicalBasis, EveryBaseVertexOfASmallTorus) {
  const Input in = from_soup(test::grid_torus(6, 4));
  for (Index v = 0; v < in.mesh.vertex_count(); ++v) {
    SCOPED_TRACE("base " + std::to_string(v));
    const CanonicalBasis basis = canonical_basis(in.mesh, in.lengths, {.base_vertex = v});
    EXPECT_EQ(basis.base_vertex, v);
    expect_canonical(in, basis);
  }
}

TEST(CanonicalBasis, BuiltinTorus) {
  check_surface(from_soup(generate_surface({.kind = SurfaceKind::Torus, .target_faces = 3000})));
}

TEST(CanonicalBasis, BuiltinGenus2To4) {
  for (int g = 2; g <= 4; ++g) {
    SCOPED_TRACE("genus " + std::to_string(g));
    const Input in = from_soup(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 3000, .genus = g}));
    ASSERT_EQ(genus_of(in.mesh), g);
    check_surface(in);
  }
}

// High genus was where routing loops as shortest paths failed: each new loop ran beside the
// ones before it, loops crowded into ever thinner lanes, and at genus 8 the refinement reached
// edges of 1e-9 of the mean and 87 times the input's faces. Rays and diagonals now run through
// the middle of the disk: the frontier between the parts nearer to either boundary arc
// (frontier_path in canonical_basis.cpp; straight Tutte chords, tutte_chord.hpp, before it gave
// 2.3, 7.2, 8.4); measured on these ~3000-face surfaces with `erlangen basis`: refined faces /
// input faces 2.2 (genus 4), 6.3 (genus 6), 6.7 (genus 8).
TEST(CanonicalBasis, BuiltinGenus5To8) {
  for (int g = 5; g <= 8; ++g) {
    SCOPED_TRACE("genus " + std::to_string(g));
    const Input in = from_soup(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 3000, .genus = g}));
    ASSERT_EQ(genus_of(in.mesh), g);
    check_surface(in);
  }
}

// The Tutte routes are the fallbacks when a frontier path fails, which no test surface makes
// happen; the option forces them for every ray and diagonal. The loops must differ from the
// default ones (or the option did nothing) and still pass every check.
TEST(CanonicalBasis, ForcedTutteRoutesGiveAVerifiedBasis) {
  for (int g = 2; g <= 3; ++g) {
    SCOPED_TRACE("genus " + std::to_string(g));
    const Input in = from_soup(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 2000, .genus = g}));
    const CanonicalBasis tutte = canonical_basis(in.mesh, in.lengths, {.tutte_routes = true});
    expect_canonical(in, tutte);
    const CanonicalBasis medial = canonical_basis(in.mesh, in.lengths);
    ASSERT_EQ(medial.status, CanonicalBasisStatus::Ok) << medial.reason;
    EXPECT_NE(tutte.refined.mesh.vertex_count(), medial.refined.mesh.vertex_count());
  }
}

TEST(CanonicalBasis, DoubleOfAnnulusAndPants) {
  const Input annulus = double_of(generate_surface({.kind = SurfaceKind::Annulus, .target_faces = 1500}));
  EXPECT_EQ(genus_of(annulus.mesh), 1);
  check_surface(annulus);
  const Input pants = double_of(generate_surface({.kind = SurfaceKind::Pants, .target_faces = 1500}));
  EXPECT_EQ(genus_of(pants.mesh), 2);
  check_surface(pants);
}

TEST(CanonicalBasis, StatusForSphereBoundaryAndBadBase) {
  const Input sphere = from_soup(test::octahedron());
  EXPECT_EQ(canonical_basis(sphere.mesh, sphere.lengths).status, CanonicalBasisStatus::GenusZero);
  const Input square = from_soup(test::grid_square(4));
  EXPECT_EQ(canonical_basis(square.mesh, square.lengths).status, CanonicalBasisStatus::NotClosed);
  EXPECT_EQ(homotopy_basis(square.mesh, square.lengths).status, HomotopyBasisStatus::NotClosed);
  const Input torus = from_soup(test::grid_torus(6, 4));
  const CanonicalBasis bad = canonical_basis(torus.mesh, torus.lengths, {.base_vertex = 1000});
  EXPECT_EQ(bad.status, CanonicalBasisStatus::InvalidBaseVertex);
  EXPECT_FALSE(bad.reason.empty());
  EXPECT_TRUE(bad.loops.empty());
}

TEST(HomotopyBasis, GreedyLoopsAreSortedAndShort) {
  const Input in = from_soup(test::grid_torus(24, 12));
  const HomotopyBasis hb = homotopy_basis(in.mesh, in.lengths, {.base_vertex = 6});
  expect_homotopy_basis(in, hb);
  ASSERT_EQ(hb.loops.size(), 2u);
  EXPECT_LE(hb.loops[0].length, hb.loops[1].length);
  // Vertex 6 = id(0, 6) is on the inner equator, so the shortest system through it is a
  // meridian (the 12-gon of radius 0.4, 2.48) and the inner equator (the 24-gon of radius 0.6,
  // 3.76).
  EXPECT_LT(hb.loops[0].length, 2.6);
  EXPECT_LT(hb.loops[1].length, 3.9);
}

TEST(BasisCheck, IntersectionOfGridTorusCircles) {
  // Hand-made loops on the 6 x 4 grid torus: the i-circle j = 0 and the j-circle i = 0.
  const Input in = from_soup(test::grid_torus(6, 4));
  const HalfedgeMesh& m = in.mesh;
  auto find = [&](Index a, Index b) {
    for (Index h = 0; h < m.halfedge_count(); ++h)
      if (m.tail(h) == a && m.head(h) == b) return h;
    return kInvalidIndex;
  };
  auto circle = [&](const std::vector<Index>& vs) {
    SurfaceLoop loop;
    loop.vertices = vs;
    for (std::size_t k = 0; k + 1 < vs.size(); ++k) loop.halfedges.push_back(find(vs[k], vs[k + 1]));
    return loop;
  };
  const SurfaceLoop u = circle({0, 4, 8, 12, 16, 20, 0});  // id(i, 0) = 4 i
  const SurfaceLoop v = circle({0, 1, 2, 3, 0});           // id(0, j) = j
  EXPECT_EQ(loop_system_defect(m, {u, v}, 0), "");
  const int uv = algebraic_intersection(m, u, v);
  EXPECT_EQ(std::abs(uv), 1);
  EXPECT_EQ(algebraic_intersection(m, v, u), -uv);
  EXPECT_EQ(algebraic_intersection(m, reversed(u), v), -uv);
  // A parallel copy of u meets v once and u never.
  const SurfaceLoop u2 = circle({1, 5, 9, 13, 17, 21, 1});
  EXPECT_EQ(algebraic_intersection(m, u, u2), 0);
  EXPECT_EQ(algebraic_intersection(m, u2, v), uv);
  const CutReading reading = read_cut_along_loops(m, {u, v}, {"a1", "b1"}, 0);
  EXPECT_EQ(reading.euler_characteristic, 1);
  EXPECT_EQ(reading.boundary_loop_count, 1);
  // The word reads a1 b1 a1^-1 b1^-1 exactly when <a1, b1> = +1.
  if (uv == 1) EXPECT_EQ(reading.word_string, "a1 b1 a1^-1 b1^-1");
  else EXPECT_EQ(reading.word_string, "a1 b1^-1 a1^-1 b1");
}

// ---- Real meshes -------------------------------------------------------------------------

TEST(CanonicalBasis, SharedClosedMeshesOfPositiveGenus) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // Every closed mesh of genus >= 1 listed in the folder's README, up to ~60k faces; the larger
  // ones are SharedLargeClosedMeshes' cases.
  const std::vector<std::string> files = {"kitten_20k.off",   "rocker_arm.off", "bob.obj",          "torus.obj",
                                          "torus_knot.obj",   "dancer.off",     "eight.off",        "eight_11k.off",
                                          "double_torus.obj", "genus2.off",     "amphora.off",      "vase.off",
                                          "joint.off",        "cup.off",        "3holes.off",       "genus3.off",
                                          "triple_torus.off", "fertility.off",  "fertility_46k.off"};
  // 9handles.off, casting.off and boot.obj (genus 9, 9, 12) are in SharedClosedMeshesOfHighGenus.
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const Input in = from_soup(read_mesh((dir / file).string()));
    ASSERT_GE(genus_of(in.mesh), 1);
    check_surface(in);
  }
}

TEST(CanonicalBasis, SharedClosedMeshesOfHighGenus) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  for (const std::string file : {"9handles.off", "casting.off", "boot.obj"}) {
    SCOPED_TRACE(file);
    check_surface(from_soup(read_mesh((dir / file).string())));
  }
}

// The closed shared meshes of genus >= 1 from 100k faces, one case each so each is timed alone:
// kitten.obj and hand.off (genus 1), feline.off and feline_900k.ply (genus 2, 100k and 898k
// faces), seahorse.off (genus 8). `erlangen basis` takes 0.5 s on each 100k one, 4.7 s at 898k.
class SharedLargeClosedMeshes : public testing::TestWithParam<std::string> {};

TEST_P(SharedLargeClosedMeshes, PassTheIndependentChecks) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const Input in = from_soup(read_mesh((dir / GetParam()).string()));
  ASSERT_GE(genus_of(in.mesh), 1);
  check_surface(in);
}

TEST(CanonicalBasis, DoublesOfSharedMeshesWithBoundary) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // The meshes with boundary up to ~30k faces (doubles up to ~60k); the genus of the double is
  // 2g + b - 1. The larger ones are in DoublesOfLargeSharedMeshes, one case each.
  const std::vector<std::string> files = {"punctured_torus.obj", "eight_hole.off", "lion_head.off",
                                          "camel_head.off",      "cow_head.obj",   "demosthenes.obj"};
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const Input in = double_of(read_mesh((dir / file).string()));
    if (genus_of(in.mesh) == 0) {
      EXPECT_EQ(canonical_basis(in.mesh, in.lengths).status, CanonicalBasisStatus::GenusZero);
      continue;
    }
    check_surface(in);
  }
}

// The doubles of the larger shared meshes with boundary, one case each so each is timed alone:
// beetle.obj, bunny_open.obj and plane_holes.obj (doubles of genus 10, 4 and 26); mask.off and
// face.obj are disks, so their doubles are spheres and must be refused as such.
// pizza.obj (genus 73 with one boundary: a double of genus 146, 100k faces, 5.3M refined faces)
// is the slowest test of the suite: ~55 s in release with both bases and all their checks
// (the 292 x 292 intersection numbers included), about three times that under ASan; it is the
// one shared double whose basis did not finish before the banded diagonals.
// bench/bench_basis.cpp times its basis alone (BENCHMARKS.md, canonical basis).
class DoublesOfLargeSharedMeshes : public testing::TestWithParam<std::string> {};

TEST_P(DoublesOfLargeSharedMeshes, PassTheIndependentChecks) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const Input in = double_of(read_mesh((dir / GetParam()).string()));
  if (genus_of(in.mesh) == 0) {  // mask.off, face.obj: disks, whose doubles are spheres
    EXPECT_EQ(canonical_basis(in.mesh, in.lengths).status, CanonicalBasisStatus::GenusZero);
    return;
  }
  check_surface(in);
}

// "plane_holes.obj" -> "PlaneHoles" (gtest's case names take no '_').
std::string case_name(const testing::TestParamInfo<std::string>& info) {
  std::string name;
  bool upper = true;
  for (char c : info.param.substr(0, info.param.find('.'))) {
    if (c == '_') {
      upper = true;
    } else {
      name += upper ? char(std::toupper(c)) : c;
      upper = false;
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(CanonicalBasis, SharedLargeClosedMeshes,
                         testing::Values("kitten.obj", "hand.off", "feline.off", "seahorse.off", "feline_900k.ply"),
                         case_name);
INSTANTIATE_TEST_SUITE_P(CanonicalBasis, DoublesOfLargeSharedMeshes,
                         testing::Values("beetle.obj", "bunny_open.obj", "mask.off", "face.obj", "plane_holes.obj",
                                         "pizza.obj"),
                         case_name);

// The retry candidates of `structure`: the default first, then farthest-point samples of the
// central vertices, so each new candidate is at least as close to the earlier ones as the one
// before it was (the greedy max-min distances never increase), checked with a Dijkstra of its own.
TEST(BaseVertexCandidates, DefaultFirstThenSpreadOut) {
  const Surface s = build_surface(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 3000, .genus = 3}));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  const std::vector<Index> candidates = base_vertex_candidates(s.mesh, lengths, 5);
  ASSERT_EQ(candidates.size(), 5u);
  EXPECT_EQ(candidates[0], default_base_vertex(s.mesh, lengths));
  auto distances_from = [&](Index source) {
    std::vector<double> d(std::size_t(s.mesh.vertex_count()), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    d[std::size_t(source)] = 0;
    heap.push({0, source});
    while (!heap.empty()) {
      const auto [dv, v] = heap.top();
      heap.pop();
      if (dv > d[std::size_t(v)]) continue;
      const Index first = s.mesh.vertex_halfedge(v);
      Index h = first;
      do {
        const Index w = s.mesh.head(h);
        const double dw = dv + lengths[HalfedgeMesh::edge(h)];
        if (dw < d[std::size_t(w)]) d[std::size_t(w)] = dw, heap.push({dw, w});
        h = s.mesh.next_outgoing(h);
      } while (h != first);
    }
    return d;
  };
  std::vector<double> nearest = distances_from(candidates[0]);
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    const double spread = nearest[std::size_t(candidates[k])];
    EXPECT_GT(spread, 0) << "candidate " << k << " repeats an earlier one";
    EXPECT_LE(spread, previous * (1 + 1e-12)) << "candidate " << k;
    previous = spread;
    const std::vector<double> d = distances_from(candidates[k]);
    for (std::size_t i = 0; i < nearest.size(); ++i) nearest[i] = std::min(nearest[i], d[i]);
  }
}

}  // namespace
}  // namespace erlangen
