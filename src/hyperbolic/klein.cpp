#include "erlangen/hyperbolic/klein.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace erlangen::hyperbolic {

Eigen::Matrix3d klein_matrix(const Mobius& phi) {
  const Complex a = phi.a(), b = phi.b();
  const Complex a2 = a * a, b2 = b * b, ab = a * b, abc = a * std::conj(b);
  Eigen::Matrix3d m;
  m << (a2 + b2).real(), (b2 - a2).imag(), 2 * ab.real(), (a2 + b2).imag(), (a2 - b2).real(), 2 * ab.imag(),
      2 * abc.real(), -2 * abc.imag(), std::norm(a) + std::norm(b);
  return m;
}

Mobius mobius_from_klein(const Eigen::Matrix3d& m_in) {
  const double det = m_in.determinant();
  if (!(std::abs(det) > 0) || !std::isfinite(det)) throw std::invalid_argument("mobius_from_klein: singular matrix");
  Eigen::Matrix3d m = m_in / std::cbrt(det);
  if (m(2, 2) < 0) m = -m;
  // a² = ((m00 + m11) + i(m10 − m01))/2, 2ab = m02 + i m12 (see klein.hpp).
  const Complex a = std::sqrt(Complex(m(0, 0) + m(1, 1), m(1, 0) - m(0, 1)) / 2.0);
  const Complex b = Complex(m(0, 2), m(1, 2)) / (2.0 * a);
  return Mobius(a, b);
}

Eigen::Vector3d homogeneous(const KleinPoint& p) { return {p.k.real(), p.k.imag(), 1.0}; }

KleinPoint dehomogenize(const Eigen::Vector3d& v) {
  if (v(2) == 0) throw std::invalid_argument("dehomogenize: point at infinity (w = 0)");
  return KleinPoint(v(0) / v(2), v(1) / v(2));
}

KleinPoint apply(const Eigen::Matrix3d& m, const KleinPoint& p) { return dehomogenize(m * homogeneous(p)); }

namespace {

Eigen::Matrix3d rotation_matrix(Complex rotation) {
  const Complex u = rotation / std::abs(rotation);
  Eigen::Matrix3d o;
  o << u.real(), -u.imag(), 0, u.imag(), u.real(), 0, 0, 0, 1;
  return o;
}

Eigen::Matrix3d paper_t(Complex z0) {
  const double x = z0.real(), y = z0.imag();
  Eigen::Matrix3d t;
  t << 1 + x * x - y * y, 2 * x * y, -2 * x, 2 * x * y, 1 - x * x + y * y, -2 * y, 2 * x, 2 * y, -1 - x * x - y * y;
  return t;
}

}  // namespace

Eigen::Matrix3d paper_klein_matrix_as_printed(const PaperMobius& p) {
  const double lambda = std::norm(p.z0) - 1;
  return (1 / lambda) * rotation_matrix(p.rotation) * paper_t(p.z0);
}

Eigen::Matrix3d paper_klein_matrix_corrected(const PaperMobius& p) {
  Eigen::Matrix3d t = paper_t(p.z0);
  t.row(2) *= -1;
  return (1 / (1 - std::norm(p.z0))) * rotation_matrix(p.rotation) * t;
}

Eigen::Matrix3d lorentz_form() { return Eigen::Vector3d(1, 1, -1).asDiagonal(); }

}  // namespace erlangen::hyperbolic
