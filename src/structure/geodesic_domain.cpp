#include "erlangen/structure/geodesic_domain.hpp"

#include "erlangen/structure/word_group.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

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

// How far a Lorentz matrix moves the origin: sinh d = |(x, y)| of its image, which keeps the
// digits of a small d where acosh(t) would lose half of them.
double origin_distance(const QuadFrame& m) {
  return double(std::asinh(std::sqrt(static_cast<long double>(m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2)))));
}

// The direct layout's corners, in its quadruple-precision frames: corner k is the origin of the
// frame C_k of the side leaving it, and corner j is seen from it as C_k^-1 C_j, a quotient of two
// frames with entries ~e^reach that cancels to O(1) keeping ~eps_quad e^(2 reach). The side maps
// are used factored, T = to from^-1, as (C_k^-1 to)(from^-1 C_j) (fuchsian_group.hpp), so a
// mismatch is measured as the group's own side mismatch is. The layout's double corners keep
// ~eps e^(2 reach) of hyperbolic accuracy instead, nothing at all beyond reach ~18.
GeodesicDomain framed_geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                                      const FuchsianGroup& group) {
  GeodesicDomain g;
  const std::size_t n = domain.sides.size();
  if (group.factored_side_maps.size() != n)
    throw std::invalid_argument("geodesic_domain: the group has " + std::to_string(group.factored_side_maps.size()) +
                                " factored side maps for " + std::to_string(n) +
                                " sides (not fuchsian_group() of this domain)");
  std::vector<QuadFrame> corner, corner_inverse;
  for (const DomainSide& side : domain.sides) {
    const Index x = side.halfedges.front();
    g.corners.push_back(layout.hyperboloid[std::size_t(domain.disk.tail(x))]);
    g.labels.push_back(side.label);
    corner.push_back(layout.halfedge_frame[std::size_t(x)]);
    corner_inverse.push_back(lorentz_inverse(corner.back()));
  }
  auto direction = [&](std::size_t from, std::size_t to) {
    const QuadPoint p = (corner_inverse[from] * corner[to]).col(2);
    return std::complex<long double>(static_cast<long double>(p.x()), static_cast<long double>(p.y()));
  };
  double angle_sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // The counter-clockwise turn from the next corner's direction to the previous one's, both
    // seen from corner k (geodesics from the origin are radial).
    double angle = double(std::arg(direction(k, (k + n - 1) % n) / direction(k, (k + 1) % n)));
    if (angle <= 0) angle += 2 * std::numbers::pi;
    g.interior_angles.push_back(angle);
    angle_sum += angle;
  }
  g.area = double(n - 2) * std::numbers::pi - angle_sum;
  for (std::size_t k = 0; k < n; ++k) {
    // T_{side k} carries the partner's end onto side k's start and the partner's start onto its end.
    const std::size_t p = std::size_t(domain.sides[k].partner);
    const FactoredSideMap& T = group.factored_side_maps[k];
    const QuadFrame from_inverse = lorentz_inverse(T.from);
    auto mismatch = [&](std::size_t to, std::size_t from) {
      return origin_distance((corner_inverse[to] * T.to) * (from_inverse * corner[from]));
    };
    g.max_side_mismatch = std::max({g.max_side_mismatch, mismatch(k, (p + 1) % n), mismatch((k + 1) % n, p)});
  }
  return g;
}

}  // namespace

GeodesicDomain geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                               const FuchsianGroup& group, const WordPlacement* placement) {
  if (placement) return factored_geodesic_domain(domain, layout, *placement);
  return framed_geodesic_domain(domain, layout, group);
}

}  // namespace erlangen
