// The flipping flow's metric brought back to the input by straightening its edges, on the
// adversarial meshes (slivers at degree-3 vertices, angles near pi) where the fixed triangulation
// cannot reach zero curvature.
#include "erlangen/flow/straightened_metric.hpp"

#include "structure_test_support.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

TEST(StraightenedMetric, AdversarialGenusTwoLivesOnTheCommonRefinement) {
  // Every third triangle split with a sliver at a degree-3 vertex (angle ~170 degrees). In the
  // surface's class a few input faces fold with straight edges (2 here), so the hyperbolic metric
  // lives on the common refinement; `erlangen structure` computes the group on it
  // (tests/app/structure_command_test.cpp, StructureCommand.*CommonRefinement*).
  const PolygonSoup soup = test::with_slivers(test::genus_soup(2, 600), 3, 0.1);
  const Surface s = build_surface(soup);
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  {
    FlowOptions fixed_options;
    fixed_options.max_iterations = 25;  // it stalls within 25 steps
    EXPECT_FALSE(vertex_scaling_flow(s.mesh, lengths, Background::Hyperbolic, fixed_options, false).converged());
  }
  UniformizationOptions options;
  options.scheme = ConformalScheme::VertexScaling;
  const Uniformization u = uniformize(s.mesh, lengths, options);
  ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
  ASSERT_TRUE(u.straightened.has_value());
  const StraightenedMetric& st = *u.straightened;
  EXPECT_GT(st.flips, 0);
  EXPECT_GT(st.moved_edges, 0);
  if (st.valid) {
    // Not on this build's mesh, but CGAL's mesher differs slightly between builds.
    EXPECT_LT(st.max_curvature_error, 1e-9);
    EXPECT_NEAR(st.area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  } else {
    EXPECT_NE(st.reason.find("common refinement"), std::string::npos) << st.reason;
    ASSERT_TRUE(u.refinement.has_value());
    EXPECT_TRUE(u.refinement->valid) << u.refinement->reason;
    EXPECT_LT(u.refinement->max_curvature_error, 1e-9);
    // Gauss-Bonnet: the hyperbolic area is -2 pi chi = 4 pi.
    EXPECT_NEAR(u.refinement->area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  }
  std::printf(
      "genus 2 with slivers: %lld flips (%lld geodesic at the input), %lld of %lld edges moved, %zu folded faces\n",
      (long long)st.flips, (long long)u.flow.input_delaunay_flips, (long long)st.moved_edges,
      (long long)s.mesh.edge_count(), st.invalid_faces.size());
}

TEST(StraightenedMetric, FoldedInputFacesAreReportedNotPassedOn) {
  // Slivers pulled only a few percent off their long side: the conformal factor pushes some
  // degree-3 vertices across their sliver's long side, so those input faces fold over in the
  // final metric (observed 1 to 5 of ~1500 faces at 2%, max |K| > 3 with them left out) and no
  // metric on the input exists with straight faces; it must be refused, never passed on. Which
  // pulls fold depends on the mesh (CGAL's mesher differs slightly between builds), so several
  // are tried (on the sanitizer build's mesh 0.003-0.01 and 0.03 folded, 0.02 did not; on the
  // release build's, 0.02 folded): at least one must fold, and every one must be consistent.
  int folding = 0;
  for (const double pull : {0.003, 0.006, 0.01, 0.02, 0.03}) {
    const Surface s = build_surface(test::with_slivers(test::genus_soup(2, 600), 3, pull));
    UniformizationOptions options;
    options.scheme = ConformalScheme::VertexScaling;
    const Uniformization u = uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), options);
    ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
    ASSERT_TRUE(u.straightened.has_value());
    const StraightenedMetric& st = *u.straightened;
    EXPECT_EQ(st.valid, st.invalid_faces.empty() && st.max_curvature_error <= 1e-10 * 2 * std::numbers::pi) << pull;
    if (st.valid) {
      EXPECT_EQ(u.mesh_lengths.size(), s.mesh.edge_count()) << pull;
      continue;
    }
    EXPECT_NE(st.reason.find("common refinement"), std::string::npos) << st.reason;
    EXPECT_EQ(u.mesh_lengths.size(), 0) << pull;
    EXPECT_EQ(u.lengths_on_input.size(), 0) << pull;
    // What the structure runs on instead (common_refinement_test.cpp checks it in full).
    ASSERT_TRUE(u.refinement.has_value()) << pull;
    EXPECT_TRUE(u.refinement->valid) << u.refinement->reason;
    if (st.invalid_faces.empty()) continue;
    ++folding;
    std::printf("genus 2, slivers at %g: %lld flips, %zu folded faces (first %lld)\n", pull, (long long)st.flips,
                st.invalid_faces.size(), (long long)st.invalid_faces.front());
  }
  EXPECT_GT(folding, 0) << "no pull folded a face: the refusal went untested";
}

TEST(StraightenedMetric, AdversarialTorusIsFlatOnTheCommonRefinement) {
  // Slivers 2% off their long side: the fixed triangulation cannot reach zero curvature, and in
  // the surface's class (its intrinsic Delaunay triangulation's, intrinsic_delaunay.hpp) the
  // final metric pushes sliver vertices across their long sides, so the straightened input folds
  // (33 faces here; in the class of the input triangulation itself, which the flow used before,
  // it did not). The refusal names the faces, and the common refinement carries the flat metric.
  const Surface s = build_surface(test::with_slivers(test::grid_torus(14, 8), 3, 0.02));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  FlowOptions fixed_options;
  fixed_options.max_iterations = 25;
  EXPECT_FALSE(vertex_scaling_flow(s.mesh, lengths, Background::Euclidean, fixed_options, false).converged());
  UniformizationOptions options;
  options.scheme = ConformalScheme::VertexScaling;
  const Uniformization u = uniformize(s.mesh, lengths, options);
  ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
  EXPECT_GT(u.flow.input_delaunay_flips, 0);
  ASSERT_TRUE(u.straightened.has_value());
  const StraightenedMetric& st = *u.straightened;
  EXPECT_FALSE(st.valid);
  EXPECT_FALSE(st.invalid_faces.empty());
  EXPECT_NE(st.reason.find("common refinement"), std::string::npos) << st.reason;
  EXPECT_EQ(u.mesh_lengths.size(), 0);
  ASSERT_TRUE(u.refinement.has_value());
  const CommonRefinement& r = *u.refinement;
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_LT(r.max_curvature_error, 1e-9);
  // Flat: the refinement's pieces tile the final metric's area.
  EXPECT_NEAR(r.area, u.flow.total_area, 1e-10 * u.flow.total_area);
  std::printf(
      "torus with slivers: %lld flips (%lld geodesic at the input), %zu folded input faces; refinement %lld faces, "
      "max |K| %.3g, area ratio - 1 %.3g\n",
      (long long)u.flow.flips, (long long)u.flow.input_delaunay_flips, st.invalid_faces.size(),
      (long long)r.mesh.face_count(), r.max_curvature_error, r.area / u.flow.total_area - 1);
}

}  // namespace
}  // namespace erlangen
