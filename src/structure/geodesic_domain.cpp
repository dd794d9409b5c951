#include "erlangen/structure/geodesic_domain.hpp"

#include "erlangen/hyperbolic/mobius.hpp"
#include "erlangen/structure/atlas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

GeodesicDomain geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout, const FuchsianGroup& group) {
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
