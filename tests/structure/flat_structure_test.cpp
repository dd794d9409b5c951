// The flat structure of a torus against answers derived by hand: flat grid tori (the lattice is
// the grid's), tori of revolution (tau = i r / sqrt(R^2 - r^2) from the conformal coordinate
// w = integral r dv / (R + r cos v)), and agreement of the layout's deck translations with the
// holomorphic 1-form.
#include "../test_meshes.hpp"
#include "../test_support.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/layout/flat_layout.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/structure/affine_atlas.hpp"
#include "erlangen/structure/flat_lattice.hpp"
#include "erlangen/structure/holomorphic_form.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"
#include "erlangen/topology/refined_metric.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace erlangen {
namespace {

using Complex = std::complex<double>;

TEST(ReduceModulus, HandComputedCases) {
  // i/2 -> -1/(i/2) = 2i by S.
  ModularReduction r = reduce_modulus({0, 0.5});
  EXPECT_NEAR(r.tau.real(), 0, 1e-15);
  EXPECT_NEAR(r.tau.imag(), 2, 1e-15);
  using Matrix = std::array<std::array<long long, 2>, 2>;
  EXPECT_EQ(r.matrix, (Matrix{{{0, -1}, {1, 0}}}));
  // 1.7 + 0.5i -> -0.3 + 0.5i (T^-2), |.|^2 = 0.34 -> (0.3 + 0.5i) / 0.34 (S) -> minus 1 (T^-1).
  r = reduce_modulus({1.7, 0.5});
  EXPECT_NEAR(r.tau.real(), 0.3 / 0.34 - 1, 1e-14);
  EXPECT_NEAR(r.tau.imag(), 0.5 / 0.34, 1e-14);
  const auto& m = r.matrix;
  EXPECT_EQ(m[0][0] * m[1][1] - m[0][1] * m[1][0], 1);
  const Complex t(1.7, 0.5);
  const Complex mapped = (double(m[0][0]) * t + double(m[0][1])) / (double(m[1][0]) * t + double(m[1][1]));
  EXPECT_NEAR(std::abs(mapped - r.tau), 0, 1e-14);
  EXPECT_THROW(reduce_modulus({0.3, -1}), std::invalid_argument);
  // Already reduced: untouched.
  r = reduce_modulus({0.3, 1.2});
  EXPECT_EQ(r.matrix, (Matrix{{{1, 0}, {0, 1}}}));
}

struct FlatPipeline {
  CanonicalBasis basis;
  FundamentalDomain domain;
  EdgeData<double> flat;  // on basis.refined.mesh
  FlatLayout layout;
  FlatLattice lattice;
  HolomorphicFormModulus holomorphic;
  AffineAtlas atlas;
};

// With `flow` false the lengths are taken to be flat already; else the flat metric of the input
// is carried over to the refined mesh, as `erlangen structure` does.
FlatPipeline run_pipeline(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, bool flow,
                          ConformalScheme scheme = ConformalScheme::CirclePacking) {
  FlatPipeline p;
  EdgeData<double> metric = lengths;
  if (flow) {
    UniformizationOptions options;
    options.scheme = scheme;
    const Uniformization u = uniformize(mesh, lengths, options);
    EXPECT_TRUE(u.flow.converged()) << u.flow.reason;
    EXPECT_EQ(u.background, Background::Euclidean);
    metric = u.flow.lengths;
  }
  p.basis = canonical_basis(mesh, lengths);
  EXPECT_EQ(p.basis.status, CanonicalBasisStatus::Ok) << p.basis.reason;
  p.domain = fundamental_domain(p.basis);
  p.flat = refined_flat_lengths(p.basis.refined, mesh, metric);
  const auto length = [&](Index h) { return p.flat[HalfedgeMesh::edge(p.domain.surface_halfedge[h])]; };
  p.layout = layout_flat_disk(p.domain.disk, length);
  p.lattice = flat_lattice(p.domain, p.layout.position);
  p.holomorphic = holomorphic_form_modulus(p.basis, p.domain);
  p.atlas = affine_atlas(p.domain, p.layout.position, p.lattice);
  return p;
}

// The n x m grid torus with the flat metric of the sheared lattice: vertex (i, j) at
// (i + shear j, j), so the periods are n and m (shear + i) and tau = m (shear + i) / n.
EdgeData<double> flat_grid_lengths(const Surface& s, int n, int m, double shear) {
  auto grid_index = [&](const Vec3& p) {
    const double u = std::atan2(p.y(), p.x());
    const double v = std::atan2(p.z(), std::hypot(p.x(), p.y()) - 1.0);
    return std::array<long, 2>{std::lround(u * n / (2 * std::numbers::pi)),
                               std::lround(v * m / (2 * std::numbers::pi))};
  };
  EdgeData<double> l(s.mesh, 0.0);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const auto a = grid_index(s.positions[s.mesh.tail(h)]), b = grid_index(s.positions[s.mesh.head(h)]);
    auto wrap = [](long d, long k) { return ((d % k) + k + k / 2) % k - k / 2; };  // into [-k/2, k/2)
    const double di = double(wrap(b[0] - a[0], n)), dj = double(wrap(b[1] - a[1], m));
    l[e] = std::hypot(di + shear * dj, dj);
  }
  return l;
}

TEST(RefinedFlatLengths, ReproduceTheRefinementsOwnLengths) {
  // canonical_basis() computes the refined lengths by its own rule (halves and medians); measuring
  // the segments inside the input triangles must give the same numbers.
  const Surface s = build_surface(test::grid_torus(3, 3));  // coarse: the basis has to refine
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  const CanonicalBasis basis = canonical_basis(s.mesh, lengths);
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok);
  ASSERT_GT(basis.refined.mesh.vertex_count(), s.mesh.vertex_count());
  const EdgeData<double> carried = refined_flat_lengths(basis.refined, s.mesh, lengths);
  double worst = 0;
  for (Index e = 0; e < basis.refined.mesh.edge_count(); ++e)
    worst = std::max(worst, std::abs(carried[e] - basis.refined.lengths[e]) / basis.refined.lengths[e]);
  EXPECT_LT(worst, 1e-12);
}

TEST(FlatStructure, GridTorusLatticeIsTheGrid) {
  for (const auto& [n, m, shear] : {std::tuple{5, 7, 0.0}, std::tuple{8, 3, 0.0}, std::tuple{6, 6, 0.3}}) {
    SCOPED_TRACE("grid " + std::to_string(n) + " x " + std::to_string(m) + ", shear " + std::to_string(shear));
    const Surface s = build_surface(test::grid_torus(n, m));
    const FlatPipeline p = run_pipeline(s.mesh, flat_grid_lengths(s, n, m, shear), false);
    const ModularReduction expected = reduce_modulus(double(m) * Complex(shear, 1) / double(n));
    EXPECT_NEAR(std::abs(p.lattice.reduced.tau - expected.tau), 0, 1e-9) << p.lattice.reduced.tau;
    EXPECT_NEAR(std::abs(p.holomorphic.reduced.tau - expected.tau), 0, 1e-9) << p.holomorphic.reduced.tau;
    // The period lattice has the grid's covolume n m.
    EXPECT_NEAR(std::abs((std::conj(p.lattice.w1) * p.lattice.w2).imag()), double(n * m), 1e-9);
    EXPECT_LT(p.lattice.max_side_mismatch, 1e-12);
    EXPECT_LT(p.lattice.max_rotation_error, 1e-12);
    EXPECT_LT(p.layout.max_relative_edge_error, 1e-12);
    EXPECT_NEAR(p.holomorphic.periods[0][0], 1, 1e-12);
    EXPECT_NEAR(p.holomorphic.periods[1][1], 1, 1e-12);
    EXPECT_NEAR(p.holomorphic.periods[0][1], 0, 1e-12);
    EXPECT_NEAR(p.holomorphic.periods[1][0], 0, 1e-12);
    EXPECT_NEAR(std::abs(p.holomorphic.wedge[0][1]), 1, 1e-12);
    EXPECT_LT(p.holomorphic.harmonic_residual, 1e-10);
    EXPECT_EQ(p.atlas.uncovered_faces, 0);
    EXPECT_LT(p.atlas.max_transition_residual, 1e-9);
  }
}

TEST(FlatStructure, TorusOfRevolutionConvergesToTheConformalModulus) {
  // Metric (R + r cos v)^2 du^2 + r^2 dv^2 = (R + r cos v)^2 (du^2 + dw^2) with
  // w = integral_0^v r ds / (R + r cos s); over a full turn w = 2 pi r / sqrt(R^2 - r^2), so the
  // periods are 2 pi and 2 pi i r / sqrt(R^2 - r^2).
  const double R = 1.0, r = 0.4;
  const ModularReduction expected = reduce_modulus({0, r / std::sqrt(R * R - r * r)});
  double previous_layout = 1, previous_form = 1;
  // Bounds: a little above the errors observed (4.3e-3 and 1.2e-3 for the layout, 1.7e-3 and
  // 5.3e-4 for the form), which fall like the square of the edge length.
  for (const auto& [faces, bound] : {std::pair{1500L, 6e-3}, std::pair{6000L, 2e-3}}) {
    const Surface s = build_surface(
        generate_surface({.kind = SurfaceKind::Torus, .target_faces = faces, .major_radius = R, .minor_radius = r}));
    const FlatPipeline p = run_pipeline(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), true);
    const double layout_error = std::abs(p.lattice.reduced.tau - expected.tau) / std::abs(expected.tau);
    const double form_error = std::abs(p.holomorphic.reduced.tau - expected.tau) / std::abs(expected.tau);
    std::printf("torus %ld faces: tau %.9f%+.9fi (error %.2e), holomorphic form %.9f%+.9fi (error %.2e), exact %.9fi\n",
                faces, p.lattice.reduced.tau.real(), p.lattice.reduced.tau.imag(), layout_error,
                p.holomorphic.reduced.tau.real(), p.holomorphic.reduced.tau.imag(), form_error, expected.tau.imag());
    EXPECT_LT(layout_error, bound);
    EXPECT_LT(form_error, bound);
    // The two methods agree to the discretization error.
    EXPECT_LT(std::abs(p.lattice.reduced.tau - p.holomorphic.reduced.tau) / std::abs(expected.tau), bound);
    EXPECT_LT(layout_error, previous_layout);
    EXPECT_LT(form_error, previous_form);
    previous_layout = layout_error, previous_form = form_error;
    EXPECT_LT(p.lattice.max_side_mismatch, 1e-9);
    EXPECT_LT(p.lattice.max_rotation_error, 1e-9);
    EXPECT_EQ(p.atlas.uncovered_faces, 0);
    EXPECT_LT(p.atlas.max_transition_residual, 1e-9);
  }
}

TEST(FlatStructure, QuadPositionsGiveTheSameLatticeAndAtlas) {
  // The lattice and atlas from positions held in quad (the rounding-free path of dancer.off) on an
  // exactly flat sheared grid: the same periods and charts as from the double positions.
  const Surface s = build_surface(test::grid_torus(6, 6));
  const FlatPipeline p = run_pipeline(s.mesh, flat_grid_lengths(s, 6, 6, 0.3), false);
  std::vector<QuadPoint2> quad;
  for (const Eigen::Vector2d& x : p.layout.position) quad.push_back(x.cast<Quad>());
  const FlatLattice lattice = flat_lattice(p.domain, quad);
  const AffineAtlas atlas = affine_atlas(p.domain, quad, lattice);
  EXPECT_LT(std::abs(lattice.tau - p.lattice.tau), 1e-15);
  EXPECT_LT(std::abs(lattice.w1 - p.lattice.w1), 1e-15 * std::abs(p.lattice.w1));
  EXPECT_LT(lattice.max_side_mismatch, 1e-12);
  ASSERT_EQ(atlas.charts.size(), p.atlas.charts.size());
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) EXPECT_EQ(atlas.charts[c].faces, p.atlas.charts[c].faces);
  EXPECT_EQ(atlas.transitions.size(), p.atlas.transitions.size());
  EXPECT_EQ(atlas.uncovered_faces, 0);
  EXPECT_EQ(atlas.folded_faces, 0);
  EXPECT_EQ(atlas.first_uncovered_face, kInvalidIndex);
  EXPECT_LT(atlas.max_transition_residual, 1e-12);
}

TEST(FlatStructure, AFoldedLayoutIsReportedAsFoldedAndUncovered) {
  // One interior vertex of the domain reflected across the opposite edge of one of its faces:
  // that face is laid out clockwise, so the domain chart folds there and (away from the sides, in
  // no other chart) the face is covered by none.
  const Surface s = build_surface(test::grid_torus(8, 8));
  const FlatPipeline p = run_pipeline(s.mesh, flat_grid_lengths(s, 8, 8, 0.0), false);
  const HalfedgeMesh& disk = p.domain.disk;
  const Index f = central_face(disk);
  const Index h = disk.face_halfedge(f);
  const Index v = disk.head(disk.next(h)), a = disk.tail(h), b = disk.head(h);
  ASSERT_FALSE(disk.is_boundary_vertex(v));
  std::vector<Eigen::Vector2d> position = p.layout.position;
  const Eigen::Vector2d e = (position[b] - position[a]).normalized(), d = position[v] - position[a];
  position[v] = position[a] + 2 * d.dot(e) * e - d;  // the mirror image across line ab
  const AffineAtlas atlas = affine_atlas(p.domain, position, p.lattice);
  EXPECT_GE(atlas.folded_faces, 1);
  EXPECT_GE(atlas.uncovered_faces, 1);
  ASSERT_NE(atlas.first_folded_face, kInvalidIndex);
  ASSERT_NE(atlas.first_uncovered_face, kInvalidIndex);
  const std::vector<Index>& folded = atlas.charts[0].folded_faces;
  EXPECT_NE(std::find(folded.begin(), folded.end(), f), folded.end());
  for (Index g : folded) {  // only faces around the moved vertex
    const Triangle t = disk.face_vertices(g);
    EXPECT_TRUE(t[0] == v || t[1] == v || t[2] == v) << g;
  }
}

// Shared real meshes, with the vertex-scaling scheme: on their skinny triangles the circle
// packing's metric is not conformal to the input (its fit error reaches 240% on torus.obj), which
// the holomorphic form exposes (structure warns about it).
FlatPipeline shared_pipeline(const std::string& file) {
  const Surface s = build_surface(read_mesh((test::shared_mesh_dir() / file).string()));
  return run_pipeline(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), true,
                      ConformalScheme::VertexScalingFixed);
}

TEST(FlatStructure, SharedTorusOfRevolution) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // torus.obj: distance from the y axis 0.75 .. 1.25 and |y| <= 0.25, so R = 1, r = 0.25 and
  // tau = i r / sqrt(R^2 - r^2), reduced i sqrt(R^2 - r^2) / r = 3.8730i. Observed relative errors:
  // 5.3e-4 (layout), 8e-5 (holomorphic form).
  const FlatPipeline p = shared_pipeline("torus.obj");
  const std::complex<double> exact(0, std::sqrt(1 - 0.25 * 0.25) / 0.25);
  EXPECT_LT(std::abs(p.lattice.reduced.tau - exact) / std::abs(exact), 1e-3) << p.lattice.reduced.tau;
  EXPECT_LT(std::abs(p.holomorphic.reduced.tau - exact) / std::abs(exact), 1e-3) << p.holomorphic.reduced.tau;
  EXPECT_LT(p.lattice.max_side_mismatch, 1e-9);
  EXPECT_LT(p.atlas.max_transition_residual, 1e-9);
  EXPECT_EQ(p.atlas.uncovered_faces, 0);
}

TEST(FlatStructure, SharedTorusKnotMethodsAgree) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // No closed form; the methods agree to 5.2e-3 relative on this coarse mesh (2880 faces,
  // |tau| = 7.1: the domain is long and thin).
  const FlatPipeline p = shared_pipeline("torus_knot.obj");
  EXPECT_LT(std::abs(p.lattice.reduced.tau - p.holomorphic.reduced.tau) / std::abs(p.holomorphic.reduced.tau), 1e-2)
      << p.lattice.reduced.tau << " " << p.holomorphic.reduced.tau;
  EXPECT_LT(p.lattice.max_side_mismatch, 1e-9);
  EXPECT_LT(p.atlas.max_transition_residual, 1e-9);
  EXPECT_EQ(p.atlas.uncovered_faces, 0);
}

}  // namespace
}  // namespace erlangen
