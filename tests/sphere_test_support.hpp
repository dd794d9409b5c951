// Helpers of the genus-0 tests: built-in spheres and ellipsoids with their edge lengths, and the
// orthogonal map that best carries one point set onto another (Kabsch), to compare spherical
// images that may differ by a rotation.
#pragma once

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

namespace erlangen::test {

struct SphereInput {
  Surface surface;
  EdgeData<double> lengths;
};

// The built-in unit sphere scaled by (ax, ay, az) along the axes (1, 1, 1: the round sphere).
inline SphereInput ellipsoid(long faces, double ax = 1, double ay = 1, double az = 1) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Sphere;
  options.target_faces = faces;
  PolygonSoup soup = generate_surface(options);
  for (Vec3& p : soup.positions) p = Vec3(ax * p.x(), ay * p.y(), az * p.z());
  SphereInput in{build_surface(soup), {}};
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

// An egg: the ellipsoid (1, 0.9, 0.8) with z -> z (1 + 0.3 z), symmetric under x -> -x and
// y -> -y but not z -> -z, so its centring is not given by symmetry.
inline SphereInput egg(long faces) {
  SphereInput in = ellipsoid(faces, 1.0, 0.9, 0.8);
  for (Vec3& p : in.surface.positions) p.z() *= 1 + 0.3 * p.z();
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

struct OrthogonalFit {
  Eigen::Matrix3d map = Eigen::Matrix3d::Identity();
  double max_residual = 0;  // max |map x_i - y_i|
};

// The orthogonal map minimizing sum |Q x_i - y_i|^2; a rotation unless `allow_reflection`.
inline OrthogonalFit fit_orthogonal_map(const std::vector<Vec3>& x, const std::vector<Vec3>& y,
                                        bool allow_reflection = false) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) h += x[i] * y[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if (!allow_reflection && (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  OrthogonalFit fit;
  fit.map = svd.matrixV() * d * svd.matrixU().transpose();
  for (std::size_t i = 0; i < x.size(); ++i)
    fit.max_residual = std::max(fit.max_residual, (fit.map * x[i] - y[i]).norm());
  return fit;
}

}  // namespace erlangen::test
