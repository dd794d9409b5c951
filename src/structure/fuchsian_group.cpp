#include "erlangen/structure/fuchsian_group.hpp"

#include <Eigen/LU>
#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <numbers>
#include <limits>
#include <type_traits>

namespace erlangen {

namespace {

// Side maps, mismatch and relation in quadruple precision, like the frames (core/quad.hpp).
using Frame = QuadFrame;
using Point = QuadPoint;

// The translation along an edge in the precision of its length (core/quad.hpp): a double
// length's sinh in long double and cosh from it in quad, a quad length's in quad.
template <typename Length>
Frame edge_translation(Length d) {
  if constexpr (std::is_same_v<Length, Quad>) return lorentz_translation_x(d);
  else return lorentz_translation_x<Quad>(d);
}

// Hyperbolic distance of two hyperboloid points from their Minkowski chord: <a - b, a - b> =
// 4 sinh^2(d / 2), accurate for nearby points in extended precision (the chord is formed in
// quadruple precision; its small value needs no more than long double after that).
long double distance(const Point& a_in, const Point& b_in) {
  // Both points are put back on the hyperboloid first: a displacement off it (a product that
  // left SO+(2,1) by rounding) is timelike and would cancel the chord.
  auto normalized = [](const Point& p) -> Point {
    return p / quad_sqrt(p.z() * p.z() - p.x() * p.x() - p.y() * p.y());
  };
  const Point c = normalized(a_in) - normalized(b_in);
  const long double chord2 = static_cast<long double>(c.x() * c.x() + c.y() * c.y() - c.z() * c.z());
  return 2 * std::asinh(std::sqrt(std::max(chord2, 0.0L)) / 2);
}

// The boost taking the hyperboloid point p to the origin (0, 0, 1).
Frame boost_to_origin(const Point& p) {
  const Quad r = quad_sqrt(p.x() * p.x() + p.y() * p.y());
  if (r == 0) return Frame::Identity();
  const Quad c = p.x() / r, s = p.y() / r;
  Frame rotate;  // takes p's direction to the +x axis
  rotate << c, s, 0, -s, c, 0, 0, 0, 1;
  Frame back;  // translation by -d along x: (sinh d, 0, cosh d) -> (0, 0, 1)
  back << p.z(), 0, -r, 0, 1, 0, -r, 0, p.z();
  return back * rotate;
}

// How far the canonical word moves points near `corner` (in the paper's order of application,
// eta(g1) first), with the generators conjugated to put the corner at the origin.
double relation_residual_at(const std::vector<Frame>& generators, const Point& corner) {
  const int genus = int(generators.size()) / 2;
  const Frame C = boost_to_origin(corner), Cinv = lorentz_inverse(C);
  std::vector<Frame> word;
  for (int i = 0; i < genus; ++i) {
    const Frame A = C * generators[2 * i] * Cinv, B = C * generators[2 * i + 1] * Cinv;
    for (const Frame& m : {A, B, lorentz_inverse(A), lorentz_inverse(B)}) word.push_back(m);
  }
  double worst = 0;
  const long double s = std::sinh(0.5L), c = std::cosh(0.5L);
  for (const Point& start : {Point(0, 0, 1), Point(s, 0, c), Point(0, s, c)}) {
    Point x = start;
    for (const Frame& m : word) {
      x = m * x;
      x /= quad_sqrt(x.z() * x.z() - x.x() * x.x() - x.y() * x.y());
    }
    const double d = double(distance(x, start));
    // A NaN (a point pushed off the hyperboloid) must not vanish in std::max.
    worst = std::isfinite(d) ? std::max(worst, d) : std::numeric_limits<double>::infinity();
  }
  return worst;
}

// The same for a group read off a domain, in local terms. Applied one letter at a time, the
// word carries a lift of the base point from corner to corner of the domain (it walks the 4g
// tiles around one lift). Each letter is re-expressed between the frames at the corner it
// starts from and the corner it lands on, L = F_to^-1 T F_from: these are O(1) matrices, and their
// product is the word's matrix conjugated by F_start. Applying the global matrices to points
// instead sends them e^13 far out at genus 4 (the domain's corners lie up to 7 from its centre),
// where even extended precision keeps few digits. Returns infinity when no start corner leads
// the walk from corner to corner (a broken domain).
//
// A side map is the quotient of two frames, T = to from^-1, each with entries ~e^d at distance d
// from the centre, so T's entries reach e^(2d) (1e11 at genus 6) and T F_from as a product of
// three such matrices would cancel from e^(3d) to O(1): too much even for quadruple precision.
// Each letter is therefore kept as its pair of frames and L = (F_to^-1 to) (from^-1 F_from),
// products of two frames each, which keep ~eps e^(2d).
using FactoredMap = FactoredSideMap;  // the map is to * from^-1

double relation_residual_around_corners(const std::vector<FactoredMap>& generators, const std::vector<Frame>& corners) {
  const int genus = int(generators.size()) / 2;
  std::vector<FactoredMap> word;
  for (int i = 0; i < genus; ++i) {
    const FactoredMap& A = generators[2 * i];
    const FactoredMap& B = generators[2 * i + 1];
    for (const FactoredMap& m : {A, B, FactoredMap{A.from, A.to}, FactoredMap{B.from, B.to}}) word.push_back(m);
  }
  const Point origin(0, 0, 1);
  // Per letter w and corner k, arrive[w][k] = F_k^-1 T.to and leave[w][k] = T.from^-1 F_k: a
  // letter's landing corner is the k whose L = arrive[w][k] leave[w][at] moves the origin least.
  // Only L's last column's z = cosh(distance) is needed to rule a corner out, and a dot product
  // in double does that where its rounding bound (3 u sum |a_i b_i|, doubled) leaves z above 2:
  // the (4g)^3 search costs double dot products, not quad matrix products, and picks the same
  // corner (one within 1e-3 has z < 2 and is always examined in quad).
  const std::size_t letters = word.size(), n = corners.size();
  std::vector<Frame> arrive(letters * n), leave(letters * n);
  std::vector<Eigen::Vector3d> arrive_row(letters * n), leave_column(letters * n);
  for (std::size_t w = 0; w < letters; ++w) {
    const Frame from_inverse = lorentz_inverse(word[w].from);
    for (std::size_t k = 0; k < n; ++k) {
      arrive[w * n + k] = lorentz_inverse(corners[k]) * word[w].to;
      leave[w * n + k] = from_inverse * corners[k];
      arrive_row[w * n + k] = arrive[w * n + k].row(2).transpose().cast<double>();
      leave_column[w * n + k] = leave[w * n + k].col(2).cast<double>();
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t first = 0; first < corners.size(); ++first) {
    std::size_t at = first;
    Frame product = Frame::Identity();
    bool walked = true;
    for (std::size_t w = 0; w < letters; ++w) {
      const Frame& leaving = leave[w * n + at];
      const Eigen::Vector3d& b = leave_column[w * n + at];
      std::size_t to = corners.size();
      long double nearest = std::numeric_limits<long double>::infinity();
      Frame local;
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d& a = arrive_row[w * n + k];
        const double z = a.dot(b);
        const double bound = 6 * std::numeric_limits<double>::epsilon() * a.cwiseAbs().dot(b.cwiseAbs());
        if (std::isfinite(z) && std::isfinite(bound) && z - bound > 2) continue;
        const Frame L = arrive[w * n + k] * leaving;
        const long double d = distance(L.col(2), origin);
        if (d < nearest) nearest = d, to = k, local = L;
      }
      if (!(nearest < 1e-3L)) {
        walked = false;
        break;
      }
      product = local * product;
      at = to;
    }
    if (!walked || at != first) continue;
    double worst = 0;
    const long double s = std::sinh(0.5L), c = std::cosh(0.5L);
    for (const Point& start : {Point(0, 0, 1), Point(s, 0, c), Point(0, s, c)}) {
      const double d = double(distance(product * start, start));
      worst = std::isfinite(d) ? std::max(worst, d) : std::numeric_limits<double>::infinity();
    }
    best = std::min(best, worst);
  }
  return best;
}

}  // namespace

double relation_residual(const FuchsianGroup& group, const HyperboloidPoint& around) {
  std::vector<Frame> generators;
  for (const Eigen::Matrix3d& g : group.generators) generators.push_back(g.cast<Quad>());
  Point p = around.cast<Quad>();
  return relation_residual_at(generators, p / quad_sqrt(p.z() * p.z() - p.x() * p.x() - p.y() * p.y()));
}

namespace {

std::vector<Frame> corner_frames(const FundamentalDomain& domain, const HyperbolicLayout& layout) {
  std::vector<Frame> corners;  // at each corner of the domain: the frame of the side leaving it
  for (const DomainSide& side : domain.sides) corners.push_back(layout.halfedge_frame[side.halfedges.front()]);
  return corners;
}

}  // namespace

double relation_residual_on_domain(const std::vector<Eigen::Matrix3d>& generators, const FundamentalDomain& domain,
                                   const HyperbolicLayout& layout) {
  std::vector<FactoredMap> g;
  for (const Eigen::Matrix3d& m : generators) g.push_back({m.cast<Quad>(), Frame::Identity()});
  return relation_residual_around_corners(g, corner_frames(domain, layout));
}

namespace {

// `edge_length(h)` returns a double or a Quad; edge_translation follows its precision.
template <typename EdgeLength>
FuchsianGroup side_pairing_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                                 const EdgeLength& edge_length) {
  FuchsianGroup group;
  const auto& F = layout.halfedge_frame;
  Frame half_turn;  // rotation by pi about the origin
  half_turn << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  std::map<std::string, Frame> by_label;
  std::map<std::string, FactoredMap> factored;
  for (const DomainSide& side : domain.sides) {
    const DomainSide& partner = domain.sides[side.partner];
    // Both sides run counter-clockwise around the disk, so the partner is traversed backwards:
    // its last vertex is glued to this side's first. The frame of a partner halfedge, turned
    // round (base at its head, pointing back, its face on the right), is carried onto the frame
    // of the side halfedge glued to it. Two halfedges are tried and the better kept: the side's
    // middle, which halves the distance the map is extrapolated along the side (an error at the
    // reference grows like e^r at distance r: best for a double metric), and the one nearest the
    // domain's centre, where frames are most accurate (best for a far-reaching domain, whose
    // sides' middles can lie much farther out than their nearest point).
    const std::size_t n = side.halfedges.size();
    if (partner.halfedges.size() != n) throw std::logic_error("paired sides of different lengths");
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < n; ++k)
      if (F[side.halfedges[k]](2, 2) < F[side.halfedges[nearest]](2, 2)) nearest = k;
    const Point origin(0, 0, 1);
    // The side map from reference halfedge `ref`, and its largest mismatch. Each glued pair is
    // compared in the frame of the side's copy, from the factored map: the product T x of a side
    // map (entries up to e^(2 reach)) and a far point rounds to eps e^(3 reach), far above what
    // the frames agree to; (F_k^-1 F_hs) (turned^-1 F_p) e3 multiplies two quotients of nearby
    // frames instead.
    auto side_map = [&](std::size_t ref) -> std::pair<FactoredMap, double> {
      const Index hs = side.halfedges[ref], hp = partner.halfedges[n - 1 - ref];
      const Frame turned = F[hp] * edge_translation(edge_length(hp)) * half_turn;
      const Frame from_partner = lorentz_inverse(turned);
      auto glued_distance = [&](const Frame& at_side, const Frame& at_partner) {
        return double(distance((lorentz_inverse(at_side) * F[hs]) * ((from_partner * at_partner) * origin), origin));
      };
      double worst = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const Index s = side.halfedges[k], p = partner.halfedges[n - 1 - k];
        // Side vertex k is tail(s); it is glued to head(p). The side's last vertex likewise.
        worst = std::max(worst, glued_distance(F[s], F[p] * edge_translation(edge_length(p))));
        if (k + 1 == n) worst = std::max(worst, glued_distance(F[s] * edge_translation(edge_length(s)), F[p]));
      }
      return {FactoredMap{F[hs], turned}, worst};
    };
    auto [map, mismatch] = side_map(n / 2);
    if (nearest != n / 2) {
      auto [other, other_mismatch] = side_map(nearest);
      if (other_mismatch < mismatch) map = other, mismatch = other_mismatch;
    }
    const Frame T = map.to * lorentz_inverse(map.from);
    factored[side.label] = map;
    group.factored_side_maps.push_back(map);
    group.max_side_mismatch = std::max(group.max_side_mismatch, mismatch);
    group.side_maps.push_back(T.cast<double>());
    by_label[side.label] = T;
  }
  const int genus = int(domain.sides.size()) / 4;
  group.names = generator_names(genus);
  std::vector<FactoredMap> generators;
  for (int i = 1; i <= genus; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    for (const std::string& label : {a + "^-1", b}) {  // eta(a_i) = T_{a_i^-1}, eta(b_i) = T_{b_i}: see the header
      generators.push_back(factored.at(label));
      group.quad_generators.push_back(by_label.at(label));
      group.generators.push_back(by_label.at(label).cast<double>());
    }
  }
  group.relation_residual = relation_residual_around_corners(generators, corner_frames(domain, layout));
  return group;
}

}  // namespace

FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::function<double(Index)>& edge_length) {
  return side_pairing_group(domain, layout, edge_length);
}

FuchsianGroup fuchsian_group(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                             const std::vector<Quad>& halfedge_length) {
  return side_pairing_group(domain, layout, [&](Index h) { return halfedge_length[std::size_t(h)]; });
}

Su11Lift su11_lift(const QuadFrame& m) {
  using C = std::complex<long double>;
  const C a2(static_cast<long double>((m(0, 0) + m(1, 1)) / 2), static_cast<long double>((m(1, 0) - m(0, 1)) / 2));
  C a = std::sqrt(a2);
  if (a.real() < 0) a = -a;
  const C b = C(static_cast<long double>(m(0, 2)), static_cast<long double>(m(1, 2))) / (2.0L * a);
  Su11Lift lift;
  lift.a = std::complex<double>(a);
  lift.b = std::complex<double>(b);
  lift.trace = double(2 * a.real());
  const long double t = std::abs(2 * a.real());
  lift.translation_length = t > 2 ? double(2 * std::acosh(t / 2)) : 0.0;
  return lift;
}

double su11_trace_of_lorentz(const Eigen::Matrix3d& lorentz) { return std::sqrt(std::max(0.0, lorentz.trace() + 1)); }

double translation_length_of_lorentz(const Eigen::Matrix3d& lorentz) {
  return 2 * std::acosh(std::max(1.0, su11_trace_of_lorentz(lorentz) / 2));
}

}  // namespace erlangen
