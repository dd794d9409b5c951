// The Fuchsian group of a closed hyperbolic surface from its fundamental domain laid out in the
// hyperbolic plane (paper §4.3): one deck transformation per generator of the canonical basis,
// as a Lorentz matrix in SO+(2,1) acting on the hyperboloid. The same matrix acts on homogeneous
// Klein coordinates (x, y, t): it is the generator's Klein-model (real projective) matrix.
//
// Side pairings: T_X is the isometry carrying the side labelled X^-1 onto the side X (the tile
// T_X(D) is D's neighbour across X). The paper multiplies words right to left,
// eta(g1 g2 ... gn) = eta(gn) o ... o eta(g1), and assigns eta(a_i) = T_{b_i^-1}, eta(b_i) = T_{a_i}
// (§4.3). Checked numerically, these two do not go together: with the paper's assignment the
// canonical relation a1 b1 a1^-1 b1^-1 ... holds only when words are multiplied left to right.
// Erlangen keeps the paper's word convention (which the paper's own eight-model table obeys) and
// takes eta(a_i) = T_{b_i}, eta(b_i) = T_{a_i^-1}, the inverses of the paper's side maps; the
// relation then holds to rounding, which `relation_residual` measures and the tests check.
#pragma once

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace erlangen {

struct FuchsianGroup {
  std::vector<std::string> names;           // a1, b1, ..., ag, bg
  std::vector<Eigen::Matrix3d> generators;  // eta(names[i]) in SO+(2,1)
  // Per side of the domain: T_X for the side's label X, and how far T_X maps the partner side's
  // vertices from this side's (max hyperbolic distance).
  std::vector<Eigen::Matrix3d> side_maps;
  double max_side_mismatch = 0;
  // How far eta(a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1) moves sample points (hyperbolic
  // distance): 0 for the identity.
  double relation_residual = 0;
};

double relation_residual(const FuchsianGroup& group);

// `edge_length(h)`: the hyperbolic length of disk halfedge h's edge, as given to the layout.
FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::function<double(Index)>& edge_length);

// Trace of the SU(1,1) lift of a Lorentz matrix L: tr(L) = |tr A|^2 - 1, so |tr A| = sqrt(tr L + 1).
double su11_trace_of_lorentz(const Eigen::Matrix3d& lorentz);
// Translation length 2 acosh(|tr A| / 2) of a hyperbolic element.
double translation_length_of_lorentz(const Eigen::Matrix3d& lorentz);

}  // namespace erlangen
