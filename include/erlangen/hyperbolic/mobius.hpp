// Orientation-preserving isometries of the Poincaré disk as SU(1,1) matrices.
//
// Gu, Luo, Yau, Computing surface hyperbolic structure and real projective structure, §2.5.1
// (the form φ(z) = e^{iθ}(z − z0)/(1 − z̄0 z)), §4.3 (the generator from two point pairs) and §4.4
// (the word convention η(γ1 γ2 … γn) = η(γn) ∘ … ∘ η(γ1)).
//
// A map is the matrix [[a, b], [b̄, ā]] with |a|² − |b|² = 1 acting by z ↦ (az + b)/(b̄z + ā).
// M and −M are the same map (PSU(1,1)); the sign is kept as computed so that products of words
// stay continuous, and everything that compares maps (`distance_to_identity`, `same_map`) ignores
// it.
#pragma once

#include "erlangen/hyperbolic/poincare.hpp"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace erlangen::hyperbolic {

// The paper's form φ(z) = e^{iθ}(z − z0)/(1 − z̄0 z): `rotation` = e^{iθ} (unit length), z0 the
// point sent to 0 (|z0| < 1).
struct PaperMobius {
  Complex rotation{1, 0};
  Complex z0{0, 0};
};

class Mobius {
 public:
  // The identity.
  Mobius() = default;
  // [[a, b], [b̄, ā]] divided by √(|a|² − |b|²); throws std::invalid_argument unless
  // |a|² − |b|² > 0 and both are finite.
  Mobius(Complex a, Complex b);

  static Mobius identity() { return {}; }
  // z ↦ e^{iθ} z.
  static Mobius rotation(double theta);
  // From the paper's form: with e^{iθ} = u², a = u/√(1−|z0|²) and b = −u z0/√(1−|z0|²), where
  // u = e^{iθ/2} is the square root of `rotation` with Re u ≥ 0 (this fixes the sign).
  // Throws std::invalid_argument when |z0| ≥ 1 or rotation = 0 (rotation is normalized to unit
  // length first).
  static Mobius from_paper(const PaperMobius& p);
  static Mobius from_paper(Complex rotation, Complex z0) { return from_paper(PaperMobius{rotation, z0}); }
  // The map taking z0 to 0 and z1 to the positive real axis (paper §4.3's μ):
  // e^{−iθ0}(z − z0)/(1 − z̄0 z) with θ0 = arg((z1 − z0)/(1 − z̄0 z1)). Needs z1 ≠ z0.
  static Mobius normalizing(const PoincarePoint& z0, const PoincarePoint& z1);
  // The unique orientation-preserving isometry with p ↦ p2 and q ↦ q2, for p ≠ q and
  // d(p, q) = d(p2, q2) (paper §4.3). It is μ1⁻¹ ∘ μ0 with μ0 = normalizing(p, q) and
  // μ1 = normalizing(p2, q2): μ0 takes p to 0 and q to the positive axis, μ1⁻¹ takes them on to p2
  // and q2. (The paper prints ψ1 = μ1 ∘ μ0⁻¹ with its μ's mapping the points *to* 0; that is
  // this map's formula only if the μ's map 0 to the points. Tests check ψ(p) = p2.)
  // When the distances differ, p ↦ p2 exactly and q goes to the point of the ray from p2 through
  // q2 at distance d(p, q); `mapping_mismatch` measures the difference.
  static Mobius mapping(const PoincarePoint& p, const PoincarePoint& q, const PoincarePoint& p2,
                        const PoincarePoint& q2);
  // |d(p, q) − d(p2, q2)|, to check the precondition of `mapping`.
  static double mapping_mismatch(const PoincarePoint& p, const PoincarePoint& q, const PoincarePoint& p2,
                                 const PoincarePoint& q2);

  Complex a() const { return a_; }
  Complex b() const { return b_; }
  // The matrix [[a, b], [b̄, ā]] row by row.
  std::array<std::array<Complex, 2>, 2> matrix() const;
  // |a|² − |b|² (1 up to rounding).
  double det() const { return std::norm(a_) - std::norm(b_); }
  // Divides by √det again (after long products).
  Mobius normalized() const { return Mobius(a_, b_); }

  // (a z + b)/(b̄ z + ā).
  Complex apply(Complex z) const;
  PoincarePoint operator()(const PoincarePoint& p) const { return PoincarePoint(apply(p.z)); }

  // (*this ∘ other)(z) = this(other(z)): the matrix product this · other.
  Mobius operator*(const Mobius& other) const;
  Mobius inverse() const { return Mobius(std::conj(a_), -b_, Raw{}); }

  // Trace 2 Re a (real for SU(1,1)); its sign depends on the lift, its absolute value does not.
  double trace() const { return 2 * a_.real(); }
  // |trace| > 2 + tolerance: a translation along an axis.
  bool is_hyperbolic(double tolerance = 1e-12) const { return std::abs(trace()) > 2 + tolerance; }
  bool is_elliptic(double tolerance = 1e-12) const { return std::abs(trace()) < 2 - tolerance; }
  // 2 acosh(|trace|/2) for a hyperbolic map, 0 otherwise.
  double translation_length() const;
  // The fixed points on the unit circle of a hyperbolic map: (repelling, attracting); points move
  // along the axis from the first towards the second. Empty when not hyperbolic.
  std::optional<std::pair<Complex, Complex>> axis_endpoints(double tolerance = 1e-12) const;

  // The paper's form: rotation = a/ā, z0 = −b/a (= the point sent to 0).
  PaperMobius to_paper() const;

  // min over ± of the max-abs entry of M ∓ I.
  double distance_to_identity() const;
  // True when the maps agree: distance_to_identity(this · other⁻¹) ≤ tolerance.
  bool same_map(const Mobius& other, double tolerance = 1e-12) const;

 private:
  struct Raw {};
  Mobius(Complex a, Complex b, Raw) : a_(a), b_(b) {}
  Complex a_{1, 0};
  Complex b_{0, 0};
};

// The map of a word γ1 γ2 … γn of the fundamental group, given the generators' maps in word order
// η(γ1), η(γ2), …, η(γn) (an inverse letter γ⁻¹ passed as η(γ)⁻¹). The paper's convention (§4.4,
// the chart transition φ_αβ = η(γn) ∘ … ∘ η(γ1)) composes them in reverse: the first letter acts
// first,
//   η(γ1 γ2 … γn) = η(γn) ∘ … ∘ η(γ1),   so η(γ1 γ2) = η(γ2) ∘ η(γ1),
// making η an anti-homomorphism for the usual left-to-right product of loops (loops are
// concatenated left to right, maps composed right to left). The product is normalized at the end.
Mobius word_product(const std::vector<Mobius>& generators_in_word_order);

// The canonical relation a1 b1 a1⁻¹ b1⁻¹ … ag bg ag⁻¹ bg⁻¹ of a closed genus-g surface, from the
// maps η(a1), η(b1), …, η(ag), η(bg) in that order, with the paper's convention; its
// distance_to_identity is the relation residual. Throws std::invalid_argument for an odd count.
Mobius canonical_relation(const std::vector<Mobius>& a1_b1_a2_b2);

}  // namespace erlangen::hyperbolic
