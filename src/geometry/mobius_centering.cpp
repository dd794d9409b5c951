#include "erlangen/geometry/mobius_centering.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace erlangen {

Vec3 mobius_sphere_map(const Vec3& a, const Vec3& x) {
  const double a2 = a.squaredNorm();
  const Vec3 numerator = (1 - a2) * (x - a) - (x - a).squaredNorm() * a;
  return numerator / (1 - 2 * a.dot(x) + a2 * x.squaredNorm());
}

MobiusCentering mobius_center(const std::vector<Vec3>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options) {
  MobiusCentering result;
  result.points = points;
  for (Vec3& p : result.points) p.normalize();
  const std::size_t n = points.size();
  auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += weight(i);
  if (n == 0 || !(total > 0)) return result;

  for (;; ++result.iterations) {
    Vec3 c = Vec3::Zero();
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      c += weight(i) * result.points[i];
      M += weight(i) * result.points[i] * result.points[i].transpose();
    }
    c /= total;
    M /= total;
    result.centroid = c;
    if (c.norm() <= options.tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations >= options.max_iterations) break;
    Vec3 a = (Eigen::Matrix3d::Identity() - M).ldlt().solve(c) / 2;
    if (!a.allFinite()) break;
    if (a.norm() > 0.5) a *= 0.5 / a.norm();
    for (Vec3& p : result.points) p = mobius_sphere_map(a, p).normalized();
  }
  return result;
}

}  // namespace erlangen
