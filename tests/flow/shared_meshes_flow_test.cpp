// The flow on the real meshes of ../shared/data/meshes (skipped when absent): the ones the
// circle-packing scheme can represent converge to zero curvature with the Gauss-Bonnet area; on
// the others (scans whose fitted angles break Thurston's condition: no circle pattern with those
// angles exists) the flow must stop with a reason, never report a metric.
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

// The paper's circle-packing scheme (the library's default is vertex scaling with flips).
Uniformization circle_packing_flow_file(const std::string& file) {
  const Surface s = build_surface(read_mesh((test::shared_mesh_dir() / file).string()));
  UniformizationOptions options;
  options.scheme = ConformalScheme::CirclePacking;
  return uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), options);
}

TEST(SharedMeshesFlow, ConvergeWhereACirclePatternExists) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // Closed meshes of genus >= 1 and meshes with boundary whose double has genus >= 1, up to
  // ~50k faces for test time (kitten.obj, 106k faces, converges too: see BENCHMARKS.md).
  for (const std::string file :
       {"kitten_20k.off",   "bob.obj",    "torus.obj",           "torus_knot.obj", "eight.off",         "eight_11k.off",
        "double_torus.obj", "genus2.off", "amphora.off",         "vase.off",       "joint.off",         "cup.off",
        "3holes.off",       "genus3.off", "triple_torus.off",    "fertility.off",  "fertility_46k.off", "9handles.off",
        "casting.off",      "boot.obj",   "punctured_torus.obj", "eight_hole.off"}) {
    SCOPED_TRACE(file);
    const Uniformization u = circle_packing_flow_file(file);
    ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
    EXPECT_LE(u.flow.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
    if (u.background == Background::Hyperbolic)
      EXPECT_NEAR(u.flow.total_area, 4 * std::numbers::pi * (u.genus - 1), 1e-9 * u.mesh.vertex_count());
    if (u.double_report) EXPECT_LT(u.double_report->mirror_symmetry_error, 1e-8);
  }
}

TEST(SharedMeshesFlow, FailCleanlyWhereNoCirclePatternExists) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // Known failures of the paper's scheme (issue 7's vertex scaling with flips is the remedy).
  for (const std::string file : {"dancer.off", "rocker_arm.off"}) {
    SCOPED_TRACE(file);
    const Uniformization u = circle_packing_flow_file(file);
    // A circle collapses; the solver notices either the collapse itself or the blocked steps.
    EXPECT_FALSE(u.flow.converged());
    EXPECT_TRUE(u.flow.status == FlowStatus::NoSolution || u.flow.status == FlowStatus::LineSearchFailed)
        << flow_status_name(u.flow.status);
    EXPECT_GT(u.flow.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
    EXPECT_FALSE(u.flow.reason.empty());
    // Judged only once stalled, and then named: the condition that fails, the scheme that works.
    if (u.flow.status == FlowStatus::NoSolution) {
      EXPECT_NE(u.flow.reason.find("Thurston's condition fails"), std::string::npos) << u.flow.reason;
      EXPECT_NE(u.flow.reason.find("stalled"), std::string::npos) << u.flow.reason;
    }
  }
}

TEST(SharedMeshesFlow, VertexScalingWithFlipsConvergesWhereCirclePackingFails) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // rocker_arm.off (20k faces, genus 1): circle packing fails (see above); the full list is the
  // table in BENCHMARKS.md (bench/flow_table.sh).
  const Surface s = build_surface(read_mesh((test::shared_mesh_dir() / "rocker_arm.off").string()));
  UniformizationOptions options;
  options.scheme = ConformalScheme::VertexScaling;
  const Uniformization u = uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), options);
  ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
  EXPECT_LE(u.flow.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
  EXPECT_GT(u.flow.flips, 0);
  EXPECT_LT(u.accuracy.max_log_cross_ratio_error, 1e-10);
  EXPECT_GT(u.accuracy.compared_edges, u.accuracy.interior_edges / 2);
}

}  // namespace
}  // namespace erlangen
