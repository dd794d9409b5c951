// The Fuchsian group of a closed hyperbolic surface from its fundamental domain laid out in the
// hyperbolic plane (paper §4.3): one deck transformation per generator of the canonical basis,
// as a Lorentz matrix in SO+(2,1) acting on the hyperboloid. The same matrix acts on homogeneous
// Klein coordinates (x, y, t): it is the generator's Klein-model (real projective) matrix.
//
// Side pairings: T_X is the isometry carrying the side labelled X^-1 onto the side X (the tile
// T_X(D) is D's neighbour across X). The paper multiplies words right to left,
// eta(g1 g2 ... gn) = eta(gn) o ... o eta(g1), and assigns eta(a_i) = T_{b_i^-1}, eta(b_i) = T_{a_i}
// (§4.3). Checked numerically on genus 3 domains, no assignment of that pattern (eta(a_i) a
// map of the b_i sides) satisfies the canonical relation in either composition order, because
// the side maps of handle i act around the corner where handle i's sides start, not around one
// common lift of the base; only the reversed handle order [a_g, b_g] ... [a_1, b_1] would hold.
// At genus 2 this cannot be seen ([a1,b1][a2,b2] = 1 iff [b1,a1][b2,a2] = 1), which is why the
// paper's genus-2 tables are consistent. With the paper's word convention the relation holds,
// in the natural order, for eta(a_i) = T_{a_i^-1} (the map carrying side a_i onto side a_i^-1)
// and eta(b_i) = T_{b_i} (carrying b_i^-1 onto b_i): each generator pairs the sides of its own
// name. Measured residuals: ~1e-11 (genus 2 and 3), against 19 for the other assignment at
// genus 3. As elements of the fundamental group, eta(a_i) is then conjugate to b_i^{+-1} and
// eta(b_i) to a_i^{+-1} (on a flat torus T_{a^-1} is the translation along b), so a generator's
// translation length is that of the closed geodesic of the other loop of its handle.
#pragma once

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace erlangen {

// A side map T = to from^-1 kept as the two frames it is the quotient of (entries ~e^d each at
// distance d from the centre; T's reach e^(2d), 1e11 at genus 6): products with it are formed as
// (F^-1 to) (from^-1 G), which keep ~eps e^(2d) where T G would cancel from e^(3d).
struct FactoredSideMap {
  QuadFrame to, from;
};

struct FuchsianGroup {
  std::vector<std::string> names;           // a1, b1, ..., ag, bg
  std::vector<Eigen::Matrix3d> generators;  // eta(names[i]) in SO+(2,1)
  // The same in quadruple precision, as computed. At genus >= 5 the entries reach 1e9-1e11 and
  // the double matrices lose the group structure (|a|^2 - |b|^2 = 1 of the SU(1,1) lift cancels
  // from 1e11): conversions (su11_lift) start from these.
  std::vector<QuadFrame> quad_generators;
  // Per side of the domain: T_X for the side's label X, and how far T_X maps the partner side's
  // vertices from this side's (max hyperbolic distance).
  std::vector<Eigen::Matrix3d> side_maps;
  // The same per side, factored: `to` the frame of the side's middle halfedge, `from` the
  // partner's halfedge glued to it, turned round (fuchsian_group.cpp).
  std::vector<FactoredSideMap> factored_side_maps;
  double max_side_mismatch = 0;
  // How far eta(a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1) moves sample points (hyperbolic
  // distance): 0 for the identity.
  double relation_residual = 0;
};

// How far the canonical word moves sample points near `around` (a lift of the base point, e.g.
// a corner of the domain, makes the evaluation well conditioned; see fuchsian_group.cpp).
double relation_residual(const FuchsianGroup& group, const HyperboloidPoint& around = HyperboloidPoint(0, 0, 1));
// The same for generators that pair the sides of a laid-out domain, evaluated corner to corner in
// the frames at the domain's corners (well conditioned however far the corners lie); infinity
// when the word does not walk from corner to corner. fuchsian_group() reports this one.
double relation_residual_on_domain(const std::vector<Eigen::Matrix3d>& generators, const FundamentalDomain& domain,
                                   const HyperbolicLayout& layout);

// `edge_length(h)`: the hyperbolic length of disk halfedge h's edge, as given to the layout.
FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::function<double(Index)>& edge_length);
// The same with quadruple-precision lengths per disk halfedge, as given to that layout.
FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::vector<Quad>& halfedge_length);

// The SU(1,1) lift [[a, b], [conj b, conj a]] of a Lorentz matrix, with a^2 = ((m00 + m11) +
// i (m10 - m01)) / 2 and b = (m02 + i m12) / (2 a) (klein.hpp), computed from the extended
// precision matrix and rounded once. hyperbolic::mobius_from_klein does the same from a double
// matrix after renormalizing by its determinant, which for entries ~1e10 cancels to noise.
// Re a >= 0 fixes the sign.
struct Su11Lift {
  std::complex<double> a, b;
  double trace = 0;               // 2 Re a
  double translation_length = 0;  // 2 acosh(|trace| / 2), 0 when |trace| <= 2
};
Su11Lift su11_lift(const QuadFrame& lorentz);

// Trace of the SU(1,1) lift of a Lorentz matrix L: tr(L) = |tr A|^2 - 1, so |tr A| = sqrt(tr L + 1).
double su11_trace_of_lorentz(const Eigen::Matrix3d& lorentz);
// Translation length 2 acosh(|tr A| / 2) of a hyperbolic element.
double translation_length_of_lorentz(const Eigen::Matrix3d& lorentz);

}  // namespace erlangen
