// The modulus of a torus from its holomorphic 1-form (Gu and Yau, "Global conformal surface
// parameterization", SGP 2003; paper §5.2): an independent check of the flat structure that needs
// neither the Ricci flow nor a layout.
//
// On the mesh with its own (input) metric and cotangent weights: for each basis loop a closed
// 1-form w0 with periods (1, 0) or (0, 1) on (a1, b1), built from a function on the fundamental
// domain that jumps by 1 across one pair of sides; the harmonic form in its cohomology class is
// w = w0 + df with the cotangent Laplace problem L f = -delta(w0) (one factorization, two
// solves). The Hodge star of a harmonic form is again harmonic, so *w1 = alpha w1 + beta w2, and
// alpha, beta follow from integral(wj ^ *w1) = <wj, w1> (the cotangent inner product) and the
// wedge products integral(wj ^ wk), here computed face by face from the Whitney forms (exact on
// closed forms: it depends only on their periods). The periods of the holomorphic form
// w1 + i *w1 on a1 and b1 give tau = period(b1) / period(a1), negated if needed so Im tau > 0.
// (Gu and Yau obtain *w by a least-squares fit of the discrete star; projecting onto the
// harmonic space by the 2x2 system above is the same in the limit and costs nothing.)
#pragma once

#include "erlangen/structure/flat_lattice.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <array>
#include <complex>

namespace erlangen {

struct HolomorphicFormModulus {
  // periods[i][j]: integral of the harmonic form w_i over loop j (a1, b1); the identity up to
  // rounding, measured on the surface loops.
  std::array<std::array<double, 2>, 2> periods{};
  std::array<std::array<double, 2>, 2> dirichlet{};  // <w_i, w_j> = sum_e cot-weight w_i(e) w_j(e)
  std::array<std::array<double, 2>, 2> wedge{};      // integral w_i ^ w_j
  double alpha = 0, beta = 0;                        // *w1 = alpha w1 + beta w2
  std::complex<double> period_a, period_b;           // of w1 + i *w1
  std::complex<double> tau;                          // Im tau > 0
  ModularReduction reduced;
  // max over vertices of |(delta w)(v)| relative to the largest sum_e |w_e w(e)| at a vertex:
  // how harmonic the solved forms are.
  double harmonic_residual = 0;
};

// Precondition: a genus-1 basis with status Ok and its domain; uses basis.refined.mesh with
// basis.refined.lengths (the input metric, exactly). \throw std::invalid_argument for genus != 1,
// SolverError when the Laplace problem cannot be factorized.
HolomorphicFormModulus holomorphic_form_modulus(const CanonicalBasis& basis, const FundamentalDomain& domain);

}  // namespace erlangen
