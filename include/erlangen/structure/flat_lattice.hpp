// The flat structure of a torus from its fundamental domain laid out in the plane (paper §5.2,
// Figure 3): the deck group is a lattice of translations Z w1 + Z w2, and the conformal class is
// the modulus tau = w2 / w1 in the upper half plane, reduced by SL(2, Z) to the standard
// fundamental domain |Re tau| <= 1/2, |tau| >= 1.
//
// Side maps follow fuchsian_group.hpp: T_X carries the side X^-1 onto the side X, and
// eta(a1) = T_{b1}, eta(b1) = T_{a1^-1}; the periods are w1 = eta(a1), w2 = eta(b1) as vectors.
// The holonomy of a flat torus is trivial, so each side map must be a pure translation: the
// rotation part is measured (`max_rotation_error`) rather than assumed.
#pragma once

#include "erlangen/layout/flat_layout.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace erlangen {

// tau' = (a tau + b) / (c tau + d) with matrix {{a, b}, {c, d}} in SL(2, Z).
struct ModularReduction {
  std::complex<double> tau;
  std::array<std::array<long long, 2>, 2> matrix{{{1, 0}, {0, 1}}};
};

// Brings tau (Im tau > 0) into |Re tau| <= 1/2, |tau| >= 1 by translations tau -> tau - n and the
// inversion tau -> -1/tau. \throw std::invalid_argument when Im tau <= 0 or tau is not finite.
ModularReduction reduce_modulus(std::complex<double> tau);

struct FlatLattice {
  std::vector<std::string> names;  // a1, b1
  // Per side of the domain: T_X as the rigid motion fitted to the side's vertices and its
  // partner's (least squares, rounded to double), and its translation part as a pure translation
  // (the difference of the two sides' centres of mass), in the precision of the positions given
  // (held in quad): the deck translation the atlas uses.
  std::vector<Eigen::Matrix3d> side_maps;
  std::vector<QuadPoint2> side_translation;
  // max over sides of the fitted rotation angle |theta|, and of the distance between the partner
  // side's vertex translated by side_translation and the side vertex glued to it, relative to |w1|
  double max_rotation_error = 0;
  double max_side_mismatch = 0;
  // eta(a1), eta(b1); w2 is negated when needed so that Im(w2 / w1) > 0 (`w2_negated`). `exact_w1`
  // and `exact_w2` are the same in the positions' precision.
  std::complex<double> w1, w2;
  QuadPoint2 exact_w1 = QuadPoint2::Zero(), exact_w2 = QuadPoint2::Zero();
  bool w2_negated = false;
  std::complex<double> tau;  // w2 / w1
  ModularReduction reduced;  // of tau; the reduced periods are c w2 + d w1 and a w2 + b w1
};

// Precondition: a genus-1 domain (four sides a1 b1 a1^-1 b1^-1) and its flat development
// (`position` per disk vertex, FlatDevelopment or FlatLayout). Positions only: side maps from the
// sides' vertices, so the quad development (flat_layout.hpp) gives its lattice without frames.
// \throw std::invalid_argument for a domain of another genus.
FlatLattice flat_lattice(const FundamentalDomain& domain, const std::vector<Eigen::Vector2d>& position);
FlatLattice flat_lattice(const FundamentalDomain& domain, const std::vector<QuadPoint2>& position);

// The lattice vector m w1 + n w2 nearest to d, as (m, n).
std::array<long long, 2> nearest_lattice_vector(const FlatLattice& lattice, const Eigen::Vector2d& d);
Eigen::Vector2d lattice_vector(const FlatLattice& lattice, const std::array<long long, 2>& mn);
// m exact_w1 + n exact_w2.
QuadPoint2 exact_lattice_vector(const FlatLattice& lattice, const std::array<long long, 2>& mn);

}  // namespace erlangen
