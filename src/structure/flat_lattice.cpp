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
    throw std::invalid_argument("reduce_modulus: tau must lie in the upper half plane, got " + std::to_string(tau.real()) +
                                " + " + std::to_string(tau.imag()) + "i");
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

}  // namespace

FlatLattice flat_lattice(const FundamentalDomain& domain, const FlatLayout& layout,
                         const std::function<double(Index)>& edge_length) {
  if (domain.sides.size() != 4)
    throw std::invalid_argument("flat_lattice: needs a genus-1 domain (4 sides), got " + std::to_string(domain.sides.size()) +
                                " sides");
  FlatLattice lattice;
  const HalfedgeMesh& disk = domain.disk;
  const auto& P = layout.position;
  std::vector<double> mismatch(domain.sides.size(), 0.0);
  std::map<std::string, Eigen::Matrix3d> by_label;
  for (std::size_t i = 0; i < domain.sides.size(); ++i) {
    const DomainSide& side = domain.sides[i];
    const DomainSide& partner = domain.sides[side.partner];
    const std::size_t n = side.halfedges.size(), mid = n / 2;
    if (partner.halfedges.size() != n) throw std::logic_error("paired sides of different lengths");
    // The partner halfedge glued to the middle one of this side, turned round, is carried onto it.
    const Index hs = side.halfedges[mid], hp = partner.halfedges[n - 1 - mid];
    const Eigen::Matrix3d turned =
        layout.halfedge_frame[hp] * affine_translation({edge_length(hp), 0}) * affine_rotation(std::numbers::pi);
    const Eigen::Matrix3d T = layout.halfedge_frame[hs] * rigid_inverse(turned);
    const std::vector<Index> s = side_vertices(disk, side), p = side_vertices(disk, partner);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Eigen::Vector3d q = T * P[p[p.size() - 1 - k]].homogeneous();
      mismatch[i] = std::max(mismatch[i], (q.head<2>() - P[s[k]]).norm());
    }
    lattice.max_rotation_error = std::max(lattice.max_rotation_error, std::abs(std::atan2(T(1, 0), T(0, 0))));
    lattice.side_maps.push_back(T);
    by_label[side.label] = T;
  }
  lattice.names = {"a1", "b1"};
  const Eigen::Matrix3d A = by_label.at("b1"), B = by_label.at("a1^-1");  // eta(a1), eta(b1)
  lattice.w1 = {A(0, 2), A(1, 2)};
  lattice.w2 = {B(0, 2), B(1, 2)};
  if ((lattice.w2 / lattice.w1).imag() < 0) {
    lattice.w2 = -lattice.w2;
    lattice.w2_negated = true;
  }
  lattice.tau = lattice.w2 / lattice.w1;
  lattice.reduced = reduce_modulus(lattice.tau);
  for (double m : mismatch) lattice.max_side_mismatch = std::max(lattice.max_side_mismatch, m / std::abs(lattice.w1));
  return lattice;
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

}  // namespace erlangen
