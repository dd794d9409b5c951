#include "erlangen/geometry/mobius_centering.hpp"

#include "../sphere_test_support.hpp"

#include <gtest/gtest.h>

namespace erlangen {
namespace {

TEST(MobiusSphereMap, KeepsTheSphereAndSendsAToTheOrigin) {
  const Vec3 a(0.3, -0.2, 0.5);
  EXPECT_LT(mobius_sphere_map(a, a).norm(), 1e-16);
  for (const Vec3& x : {Vec3(1, 0, 0), Vec3(0, 0.6, -0.8), Vec3(-0.48, 0.6, 0.64)})
    EXPECT_NEAR(mobius_sphere_map(a, x).norm(), 1.0, 1e-15);
  // A Möbius map of the sphere preserves cross ratios of chord lengths.
  const Vec3 p[4] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, -0.6, -0.8)};
  auto cross_ratio = [](const Vec3(&q)[4]) {
    return (q[0] - q[1]).norm() * (q[2] - q[3]).norm() / ((q[0] - q[2]).norm() * (q[1] - q[3]).norm());
  };
  Vec3 mapped[4];
  for (int i = 0; i < 4; ++i) mapped[i] = mobius_sphere_map(a, p[i]);
  EXPECT_NEAR(cross_ratio(mapped), cross_ratio(p), 1e-14);
}

TEST(MobiusSphereBoost, IsTheSphereMapOnTheLightCone) {
  // The boost of T_a acts on (x, 1) as T_a on x; composing boosts composes the maps.
  const Vec3 a(0.3, -0.2, 0.5), b(-0.1, 0.45, 0.2);
  const MobiusBoost ba = mobius_sphere_boost(a), bb = mobius_sphere_boost(b);
  const Eigen::Matrix4d J = Eigen::Vector4d(1, 1, 1, -1).asDiagonal();
  EXPECT_LT((ba.cast<double>().transpose() * J * ba.cast<double>() - J).norm(), 1e-15);  // Lorentz
  for (const Vec3& x : {Vec3(1, 0, 0), Vec3(0, 0.6, -0.8), Vec3(-0.48, 0.6, 0.64)}) {
    const QuadPoint q = x.cast<Quad>();
    EXPECT_LT((apply_mobius_boost(ba, q).cast<double>() - mobius_sphere_map(a, x)).norm(), 1e-15);
    EXPECT_LT((apply_mobius_boost(bb * ba, q).cast<double>() - mobius_sphere_map(b, mobius_sphere_map(a, x))).norm(),
              1e-15);
    EXPECT_NEAR(double(apply_mobius_boost(bb * ba, q).squaredNorm()), 1.0, 1e-30);
  }
}

TEST(MobiusCenter, UndoesAMobiusMapUpToARotation) {
  // The round sphere's vertices are centred by symmetry (equal areas of symmetric vertices);
  // pushed off centre by a Möbius map, centering must bring them back up to a rotation.
  const test::SphereInput in = test::ellipsoid(1280);
  const std::vector<double> w(in.surface.positions.size(), 1.0);
  const MobiusCentering original = mobius_center(in.surface.positions, w);
  ASSERT_TRUE(original.converged);
  EXPECT_EQ(original.iterations, 0);
  std::vector<Vec3> moved;
  for (const Vec3& x : in.surface.positions) moved.push_back(mobius_sphere_map(Vec3(0.5, -0.3, 0.6), x));
  const MobiusCentering centred = mobius_center(moved, w);
  ASSERT_TRUE(centred.converged);
  EXPECT_LE(centred.centroid.norm(), 1e-12);
  EXPECT_LE(centred.iterations, 12);
  EXPECT_LT(test::fit_orthogonal_map(in.surface.positions, centred.points).max_residual, 1e-10);
  // The quad points are the composed map applied once; the doubles are their rounding.
  ASSERT_EQ(centred.quad_points.size(), moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i) {
    EXPECT_EQ(centred.points[i], centred.quad_points[i].cast<double>());
    QuadPoint q = moved[i].cast<Quad>();
    q /= quad_sqrt(q.squaredNorm());  // as mobius_center normalizes its input
    EXPECT_LT(double((apply_mobius_boost(centred.map, q) - centred.quad_points[i]).squaredNorm()), 1e-60);
  }
}

}  // namespace
}  // namespace erlangen
