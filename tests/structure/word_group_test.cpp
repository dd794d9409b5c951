#include "erlangen/structure/word_group.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/flow/quad_polish.hpp"
#include "erlangen/structure/geodesic_domain.hpp"
#include "erlangen/topology/refined_metric.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

// The pipeline's basis and domain with the metric polished in quad and carried to the refined
// mesh, and the word group from it.
struct WordPipeline {
  EdgeData<Quad> refined;
  WordGroup words;
};

QuadFrame inverse_of(const QuadFrame& f) {
  const QuadFrame J = QuadPoint(1, 1, -1).asDiagonal();
  return J * f.transpose() * J;
}

WordPipeline word_pipeline(const HalfedgeMesh& mesh, const Uniformization& metric, const CanonicalBasis& basis,
                           const FundamentalDomain& domain) {
  WordPipeline w;
  const QuadPolishedMetric polished = polish_hyperbolic_metric(mesh, metric.mesh_lengths);
  EXPECT_TRUE(polished.converged) << polished.reason;
  w.refined = refined_hyperbolic_lengths(basis.refined, mesh, polished.lengths);
  w.words = word_group(basis.refined.mesh, w.refined, domain);
  EXPECT_TRUE(w.words.ok) << w.words.reason;
  return w;
}

WordPipeline word_pipeline(const test::StructureRun& p) {
  return word_pipeline(p.surface.mesh, p.metric(), p.basis(), p.domain());
}

TEST(QuadSu11, RoundTripsLorentzMatricesAndComposesLikeThem) {
  const QuadFrame a = (lorentz_rotation(0.7) * lorentz_translation_x(3.2) * lorentz_rotation(-2.1)).cast<Quad>();
  const QuadFrame b = (lorentz_translation_x(1.3) * lorentz_rotation(2.9)).cast<Quad>();
  const QuadSu11 sa = su11_from_lorentz(a), sb = su11_from_lorentz(b);
  EXPECT_LT((lorentz_from_su11(sa) - a).cast<double>().cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((lorentz_from_su11(sa * sb) - a * b).cast<double>().cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT(displacement(sa * inverse(sa)), 1e-30);
  EXPECT_GT(displacement(sa), 3.0);  // translates by 3.2
}

// Genus 3 at a few thousand faces: the canonical domain reaches ~8, where the direct quad layout
// is exact to ~1e-20, so the word group must be the same group up to one conjugation.
TEST(WordGroup, AgreesWithTheDirectLayoutsGroupAtGenusThree) {
  const test::StructureRun p = test::structure_run(3, 4000);
  const WordPipeline w = word_pipeline(p);
  ASSERT_TRUE(w.words.ok);
  // The direct group from the same quad metric.
  std::vector<Quad> halfedge_length(std::size_t(p.domain().disk.halfedge_count()));
  for (Index h = 0; h < p.domain().disk.halfedge_count(); ++h)
    halfedge_length[std::size_t(h)] = w.refined[HalfedgeMesh::edge(p.domain().surface_halfedge[std::size_t(h)])];
  const HyperbolicLayout direct_layout = layout_hyperbolic_disk(p.domain().disk, halfedge_length);
  const FuchsianGroup direct = fuchsian_group(p.domain(), direct_layout, halfedge_length);
  // The conjugation: the two frames of one halfedge of the root face.
  const Index x = p.domain().disk.face_halfedge(0);
  const QuadFrame Q = direct_layout.halfedge_frame[std::size_t(x)] *
                      inverse_of(w.words.canonical_layout.halfedge_frame[std::size_t(x)]);
  double worst = 0;
  for (std::size_t i = 0; i < direct.quad_generators.size(); ++i) {
    const QuadFrame conjugated = Q * w.words.group.quad_generators[i] * inverse_of(Q);
    worst = std::max(worst, (conjugated - direct.quad_generators[i]).cast<double>().norm() /
                                direct.quad_generators[i].cast<double>().norm());
  }
  // Every frame of the placed domain against the direct one, in its own frame.
  double frames = 0;
  for (Index h = 0; h < p.domain().disk.halfedge_count(); ++h) {
    if (p.domain().disk.is_boundary_halfedge(h)) continue;
    const QuadFrame local = inverse_of(direct_layout.halfedge_frame[std::size_t(h)]) * Q *
                            w.words.canonical_layout.halfedge_frame[std::size_t(h)];
    frames = std::max(frames, (local - QuadFrame::Identity()).cast<double>().cwiseAbs().maxCoeff());
  }
  std::printf(
      "genus 3: compact reach %.2f (%d runs, crossing mismatch %.3g), canonical reach %.2f, words up to %g; "
      "generators agree to %.3g, frames to %.3g; sides %.3g (direct %.3g), relation %.3g (direct %.3g), %.2f s\n",
      w.words.compact_reach, w.words.crossing_runs, w.words.max_crossing_mismatch, w.words.canonical_reach,
      w.words.max_word_length, worst, frames, w.words.group.max_side_mismatch, direct.max_side_mismatch,
      w.words.group.relation_residual, direct.relation_residual, w.words.seconds);
  EXPECT_LT(worst, 1e-20);
  EXPECT_LT(frames, 1e-18);
  EXPECT_LT(w.words.group.max_side_mismatch, 1e-20);
  EXPECT_LT(w.words.group.relation_residual, 1e-20);
  EXPECT_LT(w.words.compact_reach, w.words.canonical_reach);
  for (const Eigen::Matrix3d& g : w.words.group.generators) EXPECT_GT(su11_trace_of_lorentz(g), 2.0);
  // The geodesic polygon on the direct layout's quad frames and on the words' placement: one
  // polygon up to the conjugation, so the same angles, and both sides paired to quad precision.
  const GeodesicDomain framed = geodesic_domain(p.domain(), direct_layout, direct);
  const GeodesicDomain placed =
      geodesic_domain(p.domain(), w.words.canonical_layout, w.words.group, &w.words.placement);
  ASSERT_EQ(framed.interior_angles.size(), placed.interior_angles.size());
  double angles = 0;
  for (std::size_t k = 0; k < framed.interior_angles.size(); ++k)
    angles = std::max(angles, std::abs(framed.interior_angles[k] - placed.interior_angles[k]));
  std::printf("geodesic domain: sides %.3g (layout frames) / %.3g (words), angles agree to %.3g\n",
              framed.max_side_mismatch, placed.max_side_mismatch, angles);
  EXPECT_LT(framed.max_side_mismatch, 1e-20);
  EXPECT_LT(placed.max_side_mismatch, 1e-20);
  EXPECT_LT(angles, 1e-14);
  EXPECT_NEAR(framed.area, 8 * std::numbers::pi, 1e-13);
}

// boot.obj (genus 12), whose canonical domain reaches 32: refused by the direct layout (sides 1e-5).
TEST(WordGroup, SharedBootMeetsTheTargets) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const Stopwatch clock;
  // The stages before the word group, without the direct layout: the flow, the basis, the
  // loops shortened.
  const Surface surface = build_surface(read_mesh((test::shared_mesh_dir() / "boot.obj").string()));
  const EdgeData<double> input_lengths = edge_lengths_from_positions(surface.mesh, surface.positions);
  CanonicalBasis basis = canonical_basis(surface.mesh, input_lengths);
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok) << basis.reason;
  const Uniformization metric = uniformize(surface.mesh, input_lengths, UniformizationOptions{});
  ASSERT_EQ(metric.mesh_lengths.size(), surface.mesh.edge_count());
  basis.loops =
      shorten_loops(basis, refined_hyperbolic_lengths(basis.refined, surface.mesh, metric.mesh_lengths)).loops;
  const FundamentalDomain domain = fundamental_domain(basis);
  const double before = clock.seconds();
  const WordPipeline w = word_pipeline(surface.mesh, metric, basis, domain);
  ASSERT_TRUE(w.words.ok);
  std::printf(
      "boot: pipeline %.1f s; compact reach %.2f (%d runs, crossing mismatch %.3g), canonical reach %.2f, words "
      "up to %g; sides %.3g, relation %.3g, word group %.2f s\n",
      before, w.words.compact_reach, w.words.crossing_runs, w.words.max_crossing_mismatch, w.words.canonical_reach,
      w.words.max_word_length, w.words.group.max_side_mismatch, w.words.group.relation_residual, w.words.seconds);
  EXPECT_LT(w.words.group.max_side_mismatch, 1e-9);
  EXPECT_LT(w.words.group.relation_residual, 1e-9);
}

}  // namespace
}  // namespace erlangen
