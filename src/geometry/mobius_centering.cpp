#include "erlangen/geometry/mobius_centering.hpp"

#include "erlangen/core/parallel.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace erlangen {

Vec3 mobius_sphere_map(const Vec3& a, const Vec3& x) {
  const double a2 = a.squaredNorm();
  const Vec3 numerator = (1 - a2) * (x - a) - (x - a).squaredNorm() * a;
  return numerator / (1 - 2 * a.dot(x) + a2 * x.squaredNorm());
}

MobiusBoost mobius_sphere_boost(const Vec3& a) {
  const Eigen::Matrix<Quad, 3, 1> q = a.cast<Quad>();
  const Quad s = q.squaredNorm(), k = 2 / (1 - s);
  MobiusBoost b;
  b.topLeftCorner<3, 3>() = Eigen::Matrix<Quad, 3, 3>::Identity() + k * q * q.transpose();
  b.topRightCorner<3, 1>() = -k * q;
  b.bottomLeftCorner<1, 3>() = -k * q.transpose();
  b(3, 3) = (1 + s) / (1 - s);
  return b;
}

QuadPoint apply_mobius_boost(const MobiusBoost& map, const QuadPoint& x) {
  const Eigen::Matrix<Quad, 4, 1> y = map.leftCols<3>() * x + map.col(3);
  return y.head<3>() / y[3];
}

namespace {

Vec3 weighted_centroid(const std::vector<Vec3>& points, const std::vector<double>& weights, double total) {
  Vec3 c = Vec3::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) c += (weights.empty() ? 1.0 : weights[i]) * points[i];
  return c / total;
}

}  // namespace

MobiusCentering mobius_center(const std::vector<QuadPoint>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options) {
  MobiusCentering result;
  const std::size_t n = points.size();
  result.quad_points.resize(n);
  result.points.resize(n);
  // The per-point quad loops run in parallel (software quad arithmetic; the same bits as serially).
  const bool parallel = n >= std::size_t(kMinParallelItems);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t i = 0; i < n; ++i) {
    result.quad_points[i] = points[i] / quad_sqrt(points[i].squaredNorm());
    result.points[i] = result.quad_points[i].cast<double>();
  }
  auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += weight(i);
  if (n == 0 || !(total > 0)) return result;

  // Rounds of the iteration on double iterates, each ended by the composed map applied to the
  // given points in quad; a second round starts from those when rounding left their centroid
  // above the tolerance (not observed; it costs nothing otherwise).
  std::vector<Vec3> x = result.points;
  for (;;) {
    const int round_start = result.iterations;
    for (;; ++result.iterations) {
      Vec3 c = Vec3::Zero();
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < n; ++i) {
        c += weight(i) * x[i];
        M += weight(i) * x[i] * x[i].transpose();
      }
      c /= total;
      M /= total;
      result.centroid = c;
      if (c.norm() <= options.tolerance || result.iterations >= options.max_iterations) break;
      Vec3 a = (Eigen::Matrix3d::Identity() - M).ldlt().solve(c) / 2;
      if (!a.allFinite()) return result;
      if (a.norm() > 0.5) a *= 0.5 / a.norm();
      for (Vec3& p : x) p = mobius_sphere_map(a, p).normalized();
      result.map = mobius_sphere_boost(a) * result.map;
    }
    if (result.iterations > round_start) {
#pragma omp parallel for schedule(static) if (parallel)
      for (std::size_t i = 0; i < n; ++i) {
        result.quad_points[i] = apply_mobius_boost(result.map, points[i] / quad_sqrt(points[i].squaredNorm()));
        result.points[i] = result.quad_points[i].cast<double>();
      }
      result.centroid = weighted_centroid(result.points, weights, total);
    }
    result.converged = result.centroid.norm() <= options.tolerance;
    if (result.converged || result.iterations >= options.max_iterations) return result;
    x = result.points;
  }
}

MobiusCentering mobius_center(const std::vector<Vec3>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options) {
  std::vector<QuadPoint> quad(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) quad[i] = points[i].cast<Quad>();
  return mobius_center(quad, weights, options);
}

}  // namespace erlangen
