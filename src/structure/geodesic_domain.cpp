#include "erlangen/structure/geodesic_domain.hpp"

#include "erlangen/hyperbolic/mobius.hpp"
#include "erlangen/structure/atlas.hpp"
#include "erlangen/structure/word_group.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace erlangen {

namespace {

// The Poincaré point x sends the origin to: b / conj(a) = b a / |a|^2.
std::complex<long double> origin_image(const QuadSu11& x) {
  const Quad n = x.a.re * x.a.re + x.a.im * x.a.im;
  return {static_cast<long double>((x.b.re * x.a.re - x.b.im * x.a.im) / n),
          static_cast<long double>((x.b.re * x.a.im + x.b.im * x.a.re) / n)};
}
// Its distance from the origin: |b| = sinh(d / 2).
double origin_distance(const QuadSu11& x) {
  return double(2 * std::asinh(std::sqrt(static_cast<long double>(x.b.re * x.b.re + x.b.im * x.b.im))));
}

GeodesicDomain factored_geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                                        const WordPlacement& placement) {
  GeodesicDomain g;
  const std::size_t n = domain.sides.size();
  std::vector<QuadSu11> corner;  // corner k's frame: it sends the origin to the corner
  for (const DomainSide& side : domain.sides) {
    const Index x = side.halfedges.front();
    g.corners.push_back(layout.hyperboloid[std::size_t(domain.disk.tail(x))]);
    g.labels.push_back(side.label);
    corner.push_back(placement.face_element[std::size_t(domain.disk.face(x))] *
                     su11_from_lorentz(placement.compact_frame[std::size_t(x)]));
  }
  double angle_sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // Geodesics from the origin are radial: the interior angle is the counter-clockwise turn from
    // the next corner's direction to the previous one's, both seen from corner k.
    const std::complex<long double> next = origin_image(inverse(corner[k]) * corner[(k + 1) % n]);
    const std::complex<long double> previous = origin_image(inverse(corner[k]) * corner[(k + n - 1) % n]);
    double angle = double(std::arg(previous / next));
    if (angle <= 0) angle += 2 * std::numbers::pi;
    g.interior_angles.push_back(angle);
    angle_sum += angle;
  }
  g.area = double(n - 2) * std::numbers::pi - angle_sum;
  for (std::size_t k = 0; k < n; ++k) {
    // T_{side k} = left right^-1 carries the partner's end onto side k's start and the partner's
    // start onto its end; each distance from (c_k^-1 left)(right^-1 c_p), O(1) factors.
    const std::size_t p = std::size_t(domain.sides[k].partner);
    const QuadSu11 &left = placement.side_left[k], &right = placement.side_right[k];
    auto mismatch = [&](std::size_t to, std::size_t from) {
      return origin_distance((inverse(corner[to]) * left) * (inverse(right) * corner[from]));
    };
    g.max_side_mismatch = std::max({g.max_side_mismatch, mismatch(k, (p + 1) % n), mismatch((k + 1) % n, p)});
  }
  return g;
}

}  // namespace

GeodesicDomain geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout, const FuchsianGroup& group,
                               const WordPlacement* placement) {
  if (placement) return factored_geodesic_domain(domain, layout, *placement);
  using hyperbolic::PoincarePoint;
  GeodesicDomain g;
  const std::size_t n = domain.sides.size();
  for (const DomainSide& side : domain.sides) {
    g.corners.push_back(layout.hyperboloid[std::size_t(domain.disk.tail(side.halfedges.front()))]);
    g.labels.push_back(side.label);
  }
  auto poincare = [](const HyperboloidPoint& p) { return PoincarePoint(hyperboloid_to_poincare(p)); };
  double angle_sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // Move the corner to 0 with the next corner on the positive axis; the interior angle is the
    // counter-clockwise turn from the next corner's direction to the previous one's.
    const hyperbolic::Mobius m = hyperbolic::Mobius::normalizing(poincare(g.corners[k]), poincare(g.corners[(k + 1) % n]));
    double angle = std::arg(m.apply(poincare(g.corners[(k + n - 1) % n]).z));
    if (angle <= 0) angle += 2 * std::numbers::pi;
    g.interior_angles.push_back(angle);
    angle_sum += angle;
  }
  g.area = double(n - 2) * std::numbers::pi - angle_sum;
  for (std::size_t k = 0; k < n; ++k) {
    // T_{side k} carries the partner's end onto side k's start and the partner's start onto its end.
    const std::size_t p = std::size_t(domain.sides[k].partner);
    const Eigen::Matrix3d t = word_matrix(group, side_map_word(domain, group, int(k)));
    g.max_side_mismatch = std::max({g.max_side_mismatch, hyperbolic_distance(t * g.corners[(p + 1) % n], g.corners[k]),
                                    hyperbolic_distance(t * g.corners[p], g.corners[(k + 1) % n])});
  }
  return g;
}

}  // namespace erlangen
