#include "erlangen/hyperbolic/poincare.hpp"

#include <cmath>
#include <numbers>

namespace erlangen::hyperbolic {

namespace {

// 1 − |z|² as (1 − |z|)(1 + |z|): no cancellation in the factor that matters near the circle.
double one_minus_norm(Complex z) {
  const double r = std::abs(z);
  return (1 - r) * (1 + r);
}

// z ↦ (z − p)/(1 − p̄ z) and its inverse w ↦ (w + p)/(1 + p̄ w).
Complex to_origin(Complex p, Complex z) { return (z - p) / (1.0 - std::conj(p) * z); }
Complex from_origin(Complex p, Complex w) { return (w + p) / (1.0 + std::conj(p) * w); }

}  // namespace

bool inside_disk(const PoincarePoint& p) { return std::abs(p.z) < 1; }
bool inside_disk(const KleinPoint& p) { return std::abs(p.k) < 1; }

KleinPoint to_klein(const PoincarePoint& p) { return KleinPoint(2.0 * p.z / (1.0 + std::norm(p.z))); }

PoincarePoint to_poincare(const KleinPoint& p) { return PoincarePoint(p.k / (1.0 + std::sqrt(one_minus_norm(p.k)))); }

double distance(const PoincarePoint& p, const PoincarePoint& q) {
  const double num = std::abs(p.z - q.z);
  const double den = std::abs(1.0 - std::conj(q.z) * p.z);
  // (den + num)/(den − num) = (den + num)²/(den² − num²), den² − num² = (1−|p|²)(1−|q|²).
  return 2 * std::log((den + num) / std::sqrt(one_minus_norm(p.z) * one_minus_norm(q.z)));
}

double distance(const KleinPoint& p, const KleinPoint& q) { return distance(to_poincare(p), to_poincare(q)); }

PoincarePoint point_at_distance(double d, double theta) { return PoincarePoint(std::polar(std::tanh(d / 2), theta)); }

PoincarePoint geodesic_point(const PoincarePoint& p, const PoincarePoint& q, double t) {
  const Complex w = to_origin(p.z, q.z);
  const double r = std::abs(w);
  if (r == 0) return p;
  // distance() rather than 2 atanh|w|: two points near the circle far apart round |w| to 1 (a
  // domain reaching ~35), where atanh would make the figure non-finite.
  const double d = distance(p, q);
  return PoincarePoint(from_origin(p.z, std::tanh(t * d / 2) * (w / r)));
}

Geodesic geodesic_through(const PoincarePoint& p, const PoincarePoint& q, double collinear_tolerance) {
  Geodesic g;
  const Complex w = to_origin(p.z, q.z);
  const Complex u = w / std::abs(w);
  g.ideal_start = from_origin(p.z, -u);
  g.ideal_end = from_origin(p.z, u);
  // Distance of the Euclidean line pq from the origin.
  const double cross = std::imag(std::conj(p.z) * q.z);
  if (std::abs(cross) <= collinear_tolerance * std::abs(p.z - q.z)) {
    g.is_diameter = true;
    return g;
  }
  // The orthogonal circle through p and q: |c − p|² = |c|² − 1 ⇔ Re(c̄ p) = (1 + |p|²)/2, same for q.
  const double rp = (1 + std::norm(p.z)) / 2, rq = (1 + std::norm(q.z)) / 2;
  const double cx = (rp * q.z.imag() - rq * p.z.imag()) / cross;
  const double cy = (rq * p.z.real() - rp * q.z.real()) / cross;
  g.center = Complex(cx, cy);
  g.radius = std::sqrt(std::norm(g.center) - 1);
  return g;
}

GeodesicArc geodesic_arc(const PoincarePoint& p, const PoincarePoint& q, double collinear_tolerance) {
  GeodesicArc arc;
  arc.geodesic = geodesic_through(p, q, collinear_tolerance);
  arc.from = p;
  arc.to = q;
  if (!arc.geodesic.is_diameter) {
    arc.start_angle = std::arg(p.z - arc.geodesic.center);
    const double end = std::arg(q.z - arc.geodesic.center);
    arc.sweep = std::remainder(end - arc.start_angle, 2 * std::numbers::pi);
  }
  return arc;
}

Complex GeodesicArc::euclidean_point(double s) const {
  if (geodesic.is_diameter) return from.z + s * (to.z - from.z);
  return geodesic.center + std::polar(geodesic.radius, start_angle + s * sweep);
}

std::vector<Complex> GeodesicArc::polyline(int samples) const {
  std::vector<Complex> points;
  if (samples < 1) samples = 1;
  points.reserve(samples + 1);
  for (int i = 0; i <= samples; ++i) points.push_back(geodesic_point(from, to, double(i) / samples).z);
  points.back() = to.z;
  return points;
}

}  // namespace erlangen::hyperbolic
