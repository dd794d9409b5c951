#include "erlangen/structure/fuchsian_group.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <numbers>
#include <cstdio>
#include <limits>

namespace erlangen {

namespace {


}  // namespace

double relation_residual(const FuchsianGroup& group) {
  // The relator's matrix product has entries far larger than its value (the identity), so
  // multiplying matrices loses every digit; instead follow sample points through the word, one
  // generator at a time (they stay among the tiles around a corner of the domain), and measure
  // how far each lands from where it started.
  const int genus = int(group.generators.size()) / 2;
  std::vector<Eigen::Matrix3d> word;  // in the paper's order of application: eta(g1) first
  for (int i = 0; i < genus; ++i) {
    const Eigen::Matrix3d& A = group.generators[2 * i];
    const Eigen::Matrix3d& B = group.generators[2 * i + 1];
    for (const Eigen::Matrix3d& m : {A, B, lorentz_inverse(A), lorentz_inverse(B)}) word.push_back(m);
  }
  double worst = 0;
  for (const HyperboloidPoint& start : {HyperboloidPoint(0, 0, 1), HyperboloidPoint(std::sinh(1.0), 0, std::cosh(1.0)),
                                        HyperboloidPoint(0, std::sinh(1.0), std::cosh(1.0))}) {
    HyperboloidPoint x = start;
    for (const Eigen::Matrix3d& m : word) {
      x = m * x;
      x /= std::sqrt(-minkowski_dot(x, x));
    }
    // Far from the origin the word's points lose their precision and can leave the hyperboloid
    // (<x, x> >= 0 gives NaN); std::max would then silently keep the old value.
    const double d = hyperbolic_distance(x, start);
    if (!(d >= 0)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, d);
  }
  return worst;
}

FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::function<double(Index)>& edge_length) {
  FuchsianGroup group;
  const HalfedgeMesh& disk = domain.disk;
  const auto& P = layout.hyperboloid;
  auto side_vertices = [&](const DomainSide& side) {
    std::vector<Index> v;
    for (Index h : side.halfedges) v.push_back(disk.tail(h));
    v.push_back(disk.head(side.halfedges.back()));
    return v;
  };
  std::map<std::string, Eigen::Matrix3d> by_label;
  for (const DomainSide& side : domain.sides) {
    const DomainSide& partner = domain.sides[side.partner];
    const std::vector<Index> s = side_vertices(side), p = side_vertices(partner);
    // Both sides run counter-clockwise around the disk, so the partner is traversed backwards:
    // its last vertex is glued to this side's first.
    // The frame of a partner halfedge, turned round (base at its head, pointing back, its face on
    // the right), is carried onto the frame of the side halfedge glued to it. The middle of the
    // side is used: it lies closest to the domain's centre, where the frames are most accurate.
    const std::size_t n = side.halfedges.size(), mid = n / 2;
    if (partner.halfedges.size() != n) throw std::logic_error("paired sides of different lengths");
    const Index hs = side.halfedges[mid], hp = partner.halfedges[n - 1 - mid];
    const Eigen::Matrix3d turned = layout.halfedge_frame[hp] * lorentz_translation_x(edge_length(hp)) * lorentz_rotation(std::numbers::pi);
    const Eigen::Matrix3d T = layout.halfedge_frame[hs] * lorentz_inverse(turned);
    double mismatch = 0;
    for (std::size_t k = 0; k < s.size() && k < p.size(); ++k)
      mismatch = std::max(mismatch, hyperbolic_distance(T * P[p[p.size() - 1 - k]], P[s[k]]));
    if (s.size() != p.size()) mismatch = std::numeric_limits<double>::infinity();
    group.max_side_mismatch = std::max(group.max_side_mismatch, mismatch);
    group.side_maps.push_back(T);
    by_label[side.label] = T;
  }
  const int genus = int(domain.sides.size()) / 4;
  group.names = generator_names(genus);
  for (int i = 1; i <= genus; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    group.generators.push_back(by_label.at(b));          // eta(a_i) = T_{b_i}
    group.generators.push_back(by_label.at(a + "^-1"));  // eta(b_i) = T_{a_i^-1}
  }
  group.relation_residual = relation_residual(group);
  return group;
}

double su11_trace_of_lorentz(const Eigen::Matrix3d& lorentz) { return std::sqrt(std::max(0.0, lorentz.trace() + 1)); }

double translation_length_of_lorentz(const Eigen::Matrix3d& lorentz) {
  return 2 * std::acosh(std::max(1.0, su11_trace_of_lorentz(lorentz) / 2));
}

}  // namespace erlangen
