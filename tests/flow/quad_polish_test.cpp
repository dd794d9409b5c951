#include "erlangen/flow/quad_polish.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

// The flow's double metric has max |K| at the double rounding level (~1e-15 evaluated exactly);
// the polish must bring it down by many orders (quadruple precision's level is ~1e-31 per
// vertex) while moving the lengths only by the flow's own accuracy. Asserted on invariants of
// any built-in genus-g mesh, not on its digits (CGAL's mesher differs between builds).
class QuadPolish : public ::testing::TestWithParam<int> {};

TEST_P(QuadPolish, BringsTheCurvatureFarBelowDoubleAndKeepsTheLengths) {
  const int genus = GetParam();
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = genus;
  options.target_faces = 1500;
  const Surface s = build_surface(generate_surface(options));
  const Uniformization metric = uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions));
  ASSERT_TRUE(metric.flow.converged()) << metric.flow.reason;
  const QuadPolishedMetric polished = polish_hyperbolic_metric(s.mesh, metric.mesh_lengths);
  ASSERT_TRUE(polished.converged) << polished.reason;
  EXPECT_GE(polished.steps, 1);
  // Double rounding leaves more than 1e-18 (a length's 1e-16 relative rounding is a 1e-16 angle
  // change), and no more than the flow's polished residual allows.
  EXPECT_GT(polished.max_curvature_before, 1e-18);
  EXPECT_LT(polished.max_curvature_before, 1e-12);
  EXPECT_LT(polished.max_curvature_after, 1e-24);
  // Recomputed independently of the polish's own bookkeeping.
  const VertexData<Quad> k = hyperbolic_curvature(s.mesh, polished.lengths);
  Quad worst = 0, total = 0;
  for (Index v = 0; v < s.mesh.vertex_count(); ++v) worst = std::max(worst, fabsq(k[v])), total += k[v];
  EXPECT_LT(double(worst), 1e-24);
  // The lengths move by the flow's accuracy only: relative change ~1e-14, far below its 1e-10 tolerance.
  EXPECT_GT(polished.max_relative_change, 0.0);
  EXPECT_LT(polished.max_relative_change, 1e-12);
  double worst_relative = 0;
  for (Index e = 0; e < s.mesh.edge_count(); ++e)
    worst_relative = std::max(worst_relative,
                              std::abs(double(polished.lengths[e]) - metric.mesh_lengths[e]) / metric.mesh_lengths[e]);
  EXPECT_LT(worst_relative, 1e-12);
  std::printf("genus %d: max |K| %.3g -> %.3g in %d steps, lengths moved by %.3g relative, %.3f s\n", genus,
              polished.max_curvature_before, polished.max_curvature_after, polished.steps, polished.max_relative_change,
              polished.seconds);
}

INSTANTIATE_TEST_SUITE_P(GenusTwoAndThree, QuadPolish, ::testing::Values(2, 3));

// A metric that is not hyperbolic (a flat torus has no hyperbolic metric) cannot be polished:
// the polish says so instead of returning it.
TEST(QuadPolish, ReportsWhenItCannotConverge) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Torus;
  options.target_faces = 400;
  const Surface s = build_surface(generate_surface(options));
  const QuadPolishedMetric polished =
      polish_hyperbolic_metric(s.mesh, edge_lengths_from_positions(s.mesh, s.positions));
  EXPECT_FALSE(polished.converged);
  EXPECT_FALSE(polished.reason.empty());
  EXPECT_GT(polished.max_curvature_after, 1e-8);
}

}  // namespace
}  // namespace erlangen
