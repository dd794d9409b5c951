// Points of the hyperbolic plane in the Poincaré disk and the Klein disk, and the geodesics of the
// Poincaré disk.
//
// Gu, Luo, Yau, Computing surface hyperbolic structure and real projective structure, §2.5.
// The two models are related by β(z) = 2z/(1+|z|²) (paper eq. 1); both are projections of the
// hyperboloid t² − x² − y² = 1, t > 0: the Poincaré disk from (0, 0, −1), the Klein disk from the
// origin (homogeneous coordinates (x, y, t) ∝ (k, 1)).
#pragma once

#include <complex>
#include <vector>

namespace erlangen::hyperbolic {

using Complex = std::complex<double>;

// A point of the Poincaré disk, |z| < 1 (not checked: points on or beyond the circle give
// infinite or meaningless distances; `inside_disk` says which).
struct PoincarePoint {
  Complex z;
  constexpr PoincarePoint() = default;
  constexpr explicit PoincarePoint(Complex z_) : z(z_) {}
  PoincarePoint(double x, double y) : z(x, y) {}
};

// A point of the Klein disk, |k| < 1.
struct KleinPoint {
  Complex k;
  constexpr KleinPoint() = default;
  constexpr explicit KleinPoint(Complex k_) : k(k_) {}
  KleinPoint(double x, double y) : k(x, y) {}
};

bool inside_disk(const PoincarePoint& p);
bool inside_disk(const KleinPoint& p);

// β(z) = 2z/(1+|z|²).
KleinPoint to_klein(const PoincarePoint& p);
// β⁻¹(k) = k/(1+√(1−|k|²)), which equals the paper's (1−√(1−|k|²))/|k|² · k without its
// cancellation near k = 0.
PoincarePoint to_poincare(const KleinPoint& p);

// Hyperbolic distance in the disk (curvature −1), d = 2 atanh(|z−w|/|1−w̄z|), evaluated as
// 2 log((|1−w̄z| + |z−w|)/√((1−|z|²)(1−|w|²))), which keeps full relative precision near the
// ideal boundary where the atanh argument rounds to 1.
double distance(const PoincarePoint& p, const PoincarePoint& q);
// The same distance between Klein points.
double distance(const KleinPoint& p, const KleinPoint& q);

// The point at hyperbolic distance d ≥ 0 from the origin in direction θ: tanh(d/2) e^{iθ}.
PoincarePoint point_at_distance(double d, double theta);

// The point a fraction t ∈ [0, 1] of the way from p to q along the geodesic (uniform in
// hyperbolic length; t outside [0, 1] extends the geodesic).
PoincarePoint geodesic_point(const PoincarePoint& p, const PoincarePoint& q, double t);

// The geodesic through two distinct points: a diameter when p, q and 0 are collinear (within
// `collinear_tolerance` on Im(p̄q)/|p−q|, the distance of the line pq from 0), otherwise a circle
// orthogonal to the unit circle (|center|² = radius² + 1).
struct Geodesic {
  bool is_diameter = false;
  Complex center;       // circle: its center (|center| > 1); diameter: 0
  double radius = 0;    // circle: its radius; diameter: 0
  Complex ideal_start;  // the ideal endpoint beyond p (|·| = 1)
  Complex ideal_end;    // the ideal endpoint beyond q
};
Geodesic geodesic_through(const PoincarePoint& p, const PoincarePoint& q, double collinear_tolerance = 1e-12);

// The arc of that geodesic from p to q, for drawing. For a circle the arc runs from angle
// `start_angle` (of p − center) through `sweep` radians (|sweep| < π, positive counter-clockwise)
// to q; for a diameter it is the straight segment p q.
struct GeodesicArc {
  Geodesic geodesic;
  PoincarePoint from, to;
  double start_angle = 0;
  double sweep = 0;
  // Euclidean point on the drawn arc at parameter s ∈ [0, 1] (uniform in angle, or in Euclidean
  // length for a diameter); use geodesic_point for points uniform in hyperbolic length.
  Complex euclidean_point(double s) const;
  // `samples` + 1 points from p to q, uniform in hyperbolic length (a polyline for drawing).
  std::vector<Complex> polyline(int samples) const;
};
GeodesicArc geodesic_arc(const PoincarePoint& p, const PoincarePoint& q, double collinear_tolerance = 1e-12);

}  // namespace erlangen::hyperbolic
