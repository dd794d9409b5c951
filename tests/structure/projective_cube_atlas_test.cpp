#include "erlangen/structure/projective_cube_atlas.hpp"

#include "../sphere_test_support.hpp"
#include "../test_meshes.hpp"
#include "erlangen/core/error.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace erlangen {
namespace {

void expect_valid_atlas(const HalfedgeMesh& mesh, const std::vector<Vec3>& x) {
  const ProjectiveCubeAtlas atlas = projective_cube_atlas(mesh, x);
  std::size_t covered = 0;
  for (const CubeChart& chart : atlas.charts) {
    EXPECT_FALSE(chart.faces.empty()) << chart.name;
    EXPECT_EQ(chart.flipped_faces, 0) << chart.name;
    EXPECT_NEAR(chart.projection.determinant(), 1.0, 1e-15);
    covered += chart.faces.size();
    for (Index f : chart.faces)
      for (Index v : mesh.face_vertices(f)) EXPECT_GT(chart.axis.dot(x[v]), 0) << chart.name;
  }
  EXPECT_EQ(covered, std::size_t(mesh.face_count()));
  // Neighbouring cube faces only: 12 pairs, never opposite charts.
  EXPECT_EQ(atlas.transitions.size(), 12u);
  for (const ChartTransition& t : atlas.transitions) {
    EXPECT_NE(t.from / 2, t.to / 2);
    EXPECT_GT(t.shared_vertices, 0);
    // A signed permutation: one +-1 per row and column, det +1.
    EXPECT_TRUE((t.matrix * t.matrix.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-15));
    EXPECT_NEAR(t.matrix.cwiseAbs().sum(), 3.0, 1e-15);
    EXPECT_NEAR(t.matrix.determinant(), 1.0, 1e-15);
  }
  EXPECT_LT(atlas.max_transition_residual, 1e-14);
}

TEST(ProjectiveCubeAtlas, RoundSphere) {
  const test::SphereInput in = test::ellipsoid(2000);
  expect_valid_atlas(in.surface.mesh, in.surface.positions);
}

TEST(ProjectiveCubeAtlas, RotatedSphere) {
  const test::SphereInput in = test::ellipsoid(2000);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> x;
  for (const Vec3& p : in.surface.positions) x.push_back(r * p);
  expect_valid_atlas(in.surface.mesh, x);
}

TEST(ProjectiveCubeAtlas, ChartCoordinatesAreCentralProjection) {
  const test::SphereInput in = test::ellipsoid(1000);
  const ProjectiveCubeAtlas atlas = projective_cube_atlas(in.surface.mesh, in.surface.positions);
  // +z chart: (x, y) / z.
  const Vec3 p = Vec3(0.2, -0.3, 0.9).normalized();
  const Eigen::Vector2d c = chart_coordinates(atlas.charts[4], p);
  EXPECT_NEAR(c.x(), p.x() / p.z(), 1e-16);
  EXPECT_NEAR(c.y(), p.y() / p.z(), 1e-16);
}

TEST(ProjectiveCubeAtlas, RefusesAFaceTooLarge) {
  // The octahedron's faces each touch three axes: no open hemisphere of a chart holds one.
  const Surface octahedron = build_surface(test::octahedron());
  EXPECT_THROW(projective_cube_atlas(octahedron.mesh, octahedron.positions), GeometryError);
}

}  // namespace
}  // namespace erlangen
