#include "erlangen/hyperbolic/mobius.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace erlangen::hyperbolic {

Mobius::Mobius(Complex a, Complex b) {
  const double det = std::norm(a) - std::norm(b);
  if (!(det > 0) || !std::isfinite(det))
    throw std::invalid_argument("not an SU(1,1) matrix: |a|^2 - |b|^2 = " + std::to_string(det) + " (must be > 0)");
  const double s = std::sqrt(det);
  a_ = a / s;
  b_ = b / s;
}

Mobius Mobius::rotation(double theta) { return Mobius(std::polar(1.0, theta / 2), 0.0, Raw{}); }

Mobius Mobius::from_paper(const PaperMobius& p) {
  const double r = std::abs(p.rotation);
  if (!(r > 0) || !std::isfinite(r)) throw std::invalid_argument("the rotation e^{i theta} must be nonzero");
  if (!(std::abs(p.z0) < 1)) throw std::invalid_argument("z0 must lie inside the unit disk");
  // e^{iθ}(z − z0)/(1 − z̄0 z) = (u z − u z0)/(−ū z̄0 z + ū) with u² = e^{iθ}, |u| = 1:
  // a = u, b = −u z0, b̄ = −ū z̄0 as required, det = 1 − |z0|².
  Complex u = std::sqrt(p.rotation / r);  // principal root: Re u ≥ 0
  // det = 1 − |z0|² as (1 − |z0|)(1 + |z0|), exact to rounding however near the circle z0 is
  // (|z0| = 1 − 1e-16 is inside the disk; |u|² − |u z0|² would be cancellation noise there).
  const double s = std::sqrt((1 - std::abs(p.z0)) * (1 + std::abs(p.z0)));
  return Mobius(u / s, -u * p.z0 / s, Raw{});
}

Mobius Mobius::normalizing(const PoincarePoint& z0, const PoincarePoint& z1) {
  const Complex w = (z1.z - z0.z) / (1.0 - std::conj(z0.z) * z1.z);
  if (w == Complex(0, 0)) throw std::invalid_argument("normalizing: the two points coincide");
  return from_paper(std::conj(w) / std::abs(w), z0.z);  // e^{−iθ0}
}

Mobius Mobius::mapping(const PoincarePoint& p, const PoincarePoint& q, const PoincarePoint& p2,
                       const PoincarePoint& q2) {
  const Mobius mu0 = normalizing(p, q);
  const Mobius mu1 = normalizing(p2, q2);
  return mu1.inverse() * mu0;
}

double Mobius::mapping_mismatch(const PoincarePoint& p, const PoincarePoint& q, const PoincarePoint& p2,
                                const PoincarePoint& q2) {
  return std::abs(distance(p, q) - distance(p2, q2));
}

std::array<std::array<Complex, 2>, 2> Mobius::matrix() const { return {{{a_, b_}, {std::conj(b_), std::conj(a_)}}}; }

Complex Mobius::apply(Complex z) const { return (a_ * z + b_) / (std::conj(b_) * z + std::conj(a_)); }

Mobius Mobius::operator*(const Mobius& o) const {
  // [[a, b], [b̄, ā]] [[c, d], [d̄, c̄]] = [[ac + b d̄, ad + b c̄], …]: the same shape again.
  return Mobius(a_ * o.a_ + b_ * std::conj(o.b_), a_ * o.b_ + b_ * std::conj(o.a_), Raw{});
}

double Mobius::translation_length() const {
  const double t = std::abs(trace());
  return t > 2 ? 2 * std::acosh(t / 2) : 0.0;
}

std::optional<std::pair<Complex, Complex>> Mobius::axis_endpoints(double tolerance) const {
  if (!is_hyperbolic(tolerance)) return std::nullopt;
  // Fixed points: b̄ z² + (ā − a) z − b = 0, z = (i Im a ± √(Re a² − 1))/b̄ (b ≠ 0 since
  // |Re a| > 1 forces |b|² = |a|² − 1 > 0). The derivative there is 1/(b̄z + ā)² with
  // b̄z + ā = Re a ± √(Re a² − 1): the root with the sign of Re a is attracting.
  const double re = a_.real();
  const double s = std::sqrt((re - 1) * (re + 1)) * (re > 0 ? 1 : -1);
  const Complex i_im(0, a_.imag());
  const Complex bb = std::conj(b_);
  return std::make_pair((i_im - s) / bb, (i_im + s) / bb);
}

PaperMobius Mobius::to_paper() const {
  // a = u/s, b = −u z0/s: a/ā = u² = e^{iθ}, −b/a = z0.
  PaperMobius p;
  p.rotation = a_ / std::conj(a_);
  p.rotation /= std::abs(p.rotation);
  p.z0 = -b_ / a_;
  return p;
}

double Mobius::distance_to_identity() const {
  auto residual = [&](double sign) {
    const Complex d = a_ - sign;
    return std::max(std::abs(d), std::abs(b_));  // entries a ∓ 1, b, b̄, ā ∓ 1
  };
  return std::min(residual(1), residual(-1));
}

bool Mobius::same_map(const Mobius& other, double tolerance) const {
  return ((*this) * other.inverse()).distance_to_identity() <= tolerance;
}

Mobius word_product(const std::vector<Mobius>& generators_in_word_order) {
  // η(γ1 … γn) = η(γn) ∘ … ∘ η(γ1): each new letter is composed on the left.
  Mobius m;
  for (const Mobius& g : generators_in_word_order) m = g * m;
  return m.normalized();
}

Mobius canonical_relation(const std::vector<Mobius>& g) {
  if (g.size() % 2 != 0) throw std::invalid_argument("canonical_relation: needs a1, b1, ..., ag, bg (an even count)");
  std::vector<Mobius> word;
  for (std::size_t i = 0; i < g.size(); i += 2) {
    const Mobius& a = g[i];
    const Mobius& b = g[i + 1];
    word.insert(word.end(), {a, b, a.inverse(), b.inverse()});
  }
  return word_product(word);
}

}  // namespace erlangen::hyperbolic
