#include "erlangen/structure/flat_lattice.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace erlangen {

ModularReduction reduce_modulus(std::complex<double> tau) {
  if (!(tau.imag() > 0) || !std::isfinite(tau.real()) || !std::isfinite(tau.imag()))
    throw std::invalid_argument("reduce_modulus: tau must lie in the upper half plane, got " +
                                std::to_string(tau.real()) + " + " + std::to_string(tau.imag()) + "i");
  using M = std::array<std::array<long long, 2>, 2>;
  auto times = [](const M& x, const M& y) {
    M z{};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) z[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j];
    return z;
  };
  ModularReduction r;
  std::complex<double> t = tau;
  // Each inversion raises Im tau by the factor 1/|tau|^2 > 1; the slack keeps |tau| = 1 (to
  // rounding) from flipping back and forth.
  for (int step = 0; step < 10000; ++step) {
    const long long n = std::llround(t.real());
    if (n != 0) {
      t -= double(n);
      r.matrix = times(M{{{1, -n}, {0, 1}}}, r.matrix);
    }
    if (std::norm(t) >= 1 - 1e-12) break;
    t = -1.0 / t;
    r.matrix = times(M{{{0, -1}, {1, 0}}}, r.matrix);
  }
  // Recomputed from the matrix so that tau' and the matrix agree exactly.
  const auto& m = r.matrix;
  r.tau = (double(m[0][0]) * tau + double(m[0][1])) / (double(m[1][0]) * tau + double(m[1][1]));
  return r;
}

namespace {

std::vector<Index> side_vertices(const HalfedgeMesh& disk, const DomainSide& side) {
  std::vector<Index> v;
  for (Index h : side.halfedges) v.push_back(disk.tail(h));
  v.push_back(disk.head(side.halfedges.back()));
  return v;
}

template <typename Real>
FlatLattice lattice_from_positions(const FundamentalDomain& domain, const std::vector<PlanarPoint<Real>>& P) {
  using Point = PlanarPoint<Real>;
  if (domain.sides.size() != 4)
    throw std::invalid_argument("flat_lattice: needs a genus-1 domain (4 sides), got " +
                                std::to_string(domain.sides.size()) + " sides");
  FlatLattice lattice;
  const HalfedgeMesh& disk = domain.disk;
  std::vector<Real> mismatch(domain.sides.size(), Real(0));
  std::map<std::string, QuadPoint2> by_label;
  for (std::size_t i = 0; i < domain.sides.size(); ++i) {
    const DomainSide& side = domain.sides[i];
    const DomainSide& partner = domain.sides[side.partner];
    const std::vector<Index> s = side_vertices(disk, side), p = side_vertices(disk, partner);
    if (p.size() != s.size()) throw std::logic_error("paired sides of different lengths");
    // T_X carries partner vertex p[n - k] onto s[k]. The deck translation is the difference of
    // the two sides' centres of mass; the rotation is fitted by least squares (2D Procrustes:
    // the argument of sum conj(p - cp) (s - cs)) and measured, not applied: a flat torus has
    // trivial holonomy. Departs from the paper's side map from one halfedge's frame: positions
    // are all the quad development has, and a whole side averages their rounding.
    const std::size_t n = s.size();
    Point cs = Point::Zero(), cp = Point::Zero();
    for (std::size_t k = 0; k < n; ++k) cs += P[s[k]], cp += P[p[n - 1 - k]];
    cs /= Real(n), cp /= Real(n);
    Real dot = 0, cross = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Point a = P[p[n - 1 - k]] - cp, b = P[s[k]] - cs;
      dot += a.x() * b.x() + a.y() * b.y();
      cross += a.x() * b.y() - a.y() * b.x();
    }
    const double theta = std::atan2(double(cross), double(dot));
    const Point t = cs - cp;
    for (std::size_t k = 0; k < n; ++k) {
      const Point miss = P[p[n - 1 - k]] + t - P[s[k]];
      mismatch[i] = std::max(mismatch[i], Real(miss.squaredNorm()));
    }
    lattice.max_rotation_error = std::max(lattice.max_rotation_error, std::abs(theta));
    const Eigen::Vector2d centre_s(double(cs.x()), double(cs.y())), centre_p(double(cp.x()), double(cp.y()));
    const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(theta).toRotationMatrix();
    lattice.side_maps.push_back(affine_translation(centre_s - rotation * centre_p) * affine_rotation(theta));
    lattice.side_translation.push_back(t.template cast<Quad>());
    by_label[side.label] = lattice.side_translation.back();
  }
  lattice.names = {"a1", "b1"};
  lattice.exact_w1 = by_label.at("b1");     // eta(a1)
  lattice.exact_w2 = by_label.at("a1^-1");  // eta(b1)
  lattice.w1 = {double(lattice.exact_w1.x()), double(lattice.exact_w1.y())};
  lattice.w2 = {double(lattice.exact_w2.x()), double(lattice.exact_w2.y())};
  if ((lattice.w2 / lattice.w1).imag() < 0) {
    lattice.w2 = -lattice.w2;
    lattice.exact_w2 = -lattice.exact_w2;
    lattice.w2_negated = true;
  }
  lattice.tau = lattice.w2 / lattice.w1;
  lattice.reduced = reduce_modulus(lattice.tau);
  for (Real m : mismatch)
    lattice.max_side_mismatch = std::max(lattice.max_side_mismatch, std::sqrt(double(m)) / std::abs(lattice.w1));
  return lattice;
}

}  // namespace

FlatLattice flat_lattice(const FundamentalDomain& domain, const std::vector<Eigen::Vector2d>& position) {
  return lattice_from_positions<double>(domain, position);
}

FlatLattice flat_lattice(const FundamentalDomain& domain, const std::vector<QuadPoint2>& position) {
  return lattice_from_positions<Quad>(domain, position);
}

std::array<long long, 2> nearest_lattice_vector(const FlatLattice& lattice, const Eigen::Vector2d& d) {
  Eigen::Matrix2d basis;
  basis << lattice.w1.real(), lattice.w2.real(), lattice.w1.imag(), lattice.w2.imag();
  const Eigen::Vector2d mn = basis.inverse() * d;
  return {std::llround(mn.x()), std::llround(mn.y())};
}

Eigen::Vector2d lattice_vector(const FlatLattice& lattice, const std::array<long long, 2>& mn) {
  const std::complex<double> z = double(mn[0]) * lattice.w1 + double(mn[1]) * lattice.w2;
  return {z.real(), z.imag()};
}

QuadPoint2 exact_lattice_vector(const FlatLattice& lattice, const std::array<long long, 2>& mn) {
  return Quad(mn[0]) * lattice.exact_w1 + Quad(mn[1]) * lattice.exact_w2;
}

}  // namespace erlangen
