#include "erlangen/structure/word_group.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/homotopy_basis.hpp"

#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>

namespace erlangen {

namespace {

QuadComplex operator*(const QuadComplex& x, const QuadComplex& y) {
  return {x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
}
QuadComplex operator+(const QuadComplex& x, const QuadComplex& y) { return {x.re + y.re, x.im + y.im}; }
QuadComplex operator-(const QuadComplex& x, const QuadComplex& y) { return {x.re - y.re, x.im - y.im}; }
QuadComplex conj(const QuadComplex& x) { return {x.re, -x.im}; }
Quad norm(const QuadComplex& x) { return x.re * x.re + x.im * x.im; }

// The root with Re >= 0, without cancellation: the smaller part from the larger.
QuadComplex complex_sqrt(const QuadComplex& z) {
  const Quad r = quad_sqrt(norm(z));
  if (r == 0) return {0, 0};
  if (z.re >= 0) {
    const Quad re = quad_sqrt((r + z.re) / 2);
    return {re, z.im / (2 * re)};
  }
  Quad im = quad_sqrt((r - z.re) / 2);
  if (z.im < 0) im = -im;
  return {z.im / (2 * im), im};
}

QuadComplex divide(const QuadComplex& x, const QuadComplex& y) {
  const Quad n = norm(y);
  const QuadComplex p = x * conj(y);
  return {p.re / n, p.im / n};
}

QuadSu11 translation_from_origin(Quad distance, Quad cos_direction, Quad sin_direction) {
  const Quad s = sinhq(distance / 2), c = quad_sqrt(1 + s * s);
  return {{c, 0}, {s * cos_direction, s * sin_direction}};
}

}  // namespace

QuadSu11 operator*(const QuadSu11& x, const QuadSu11& y) {
  return {x.a * y.a + x.b * conj(y.b), x.a * y.b + x.b * conj(y.a)};
}

QuadSu11 inverse(const QuadSu11& x) { return {conj(x.a), {-x.b.re, -x.b.im}}; }

QuadSu11 su11_from_lorentz(const QuadFrame& m) {
  const QuadComplex a = complex_sqrt({(m(0, 0) + m(1, 1)) / 2, (m(1, 0) - m(0, 1)) / 2});
  const QuadComplex b = divide({m(0, 2) / 2, m(1, 2) / 2}, a);
  return {a, b};
}

QuadFrame lorentz_from_su11(const QuadSu11& x) {
  const QuadComplex a2 = x.a * x.a, b2 = x.b * x.b, ab = x.a * x.b, abbar = x.a * conj(x.b);
  const QuadComplex sum = a2 + b2, diff = a2 - b2;
  QuadFrame m;
  m << sum.re, -diff.im, 2 * ab.re,  //
      sum.im, diff.re, 2 * ab.im,    //
      2 * abbar.re, -2 * abbar.im, norm(x.a) + norm(x.b);
  return m;
}

double displacement(const QuadSu11& x) {
  // Conjugated to put each sample point at the origin, where the map moves it by 2 asinh |b|.
  double worst = 0;
  const Quad r = Quad(0.5);
  for (const QuadSu11& c : {QuadSu11{}, translation_from_origin(r, 1, 0), translation_from_origin(r, 0, 1)}) {
    const QuadSu11 y = inverse(c) * x * c;
    const double d = double(2 * std::asinh(std::sqrt(static_cast<long double>(norm(y.b)))));
    worst = std::isfinite(d) ? std::max(worst, d) : std::numeric_limits<double>::infinity();
  }
  return worst;
}

WordGroup word_group(const HalfedgeMesh& surface, const EdgeData<Quad>& lengths, const FundamentalDomain& domain,
                     const WordGroupOptions& options) {
  const Stopwatch clock;
  WordGroup out;
  const int genus = int(domain.sides.size()) / 4;

  // 1. The compact domain: the surface cut along a short loop system, laid out in quad.
  EdgeData<double> rounded(surface);
  for (Index e = 0; e < surface.edge_count(); ++e) rounded[e] = double(lengths[e]);
  HomotopyBasisOptions basis_options;
  basis_options.base_vertex = options.compact_base_vertex;
  const HomotopyBasis loops = homotopy_basis(surface, rounded, basis_options);
  if (loops.status != HomotopyBasisStatus::Ok) {
    out.reason = "the short loop system: " + loops.reason;
    return out;
  }
  out.compact_base_vertex = loops.base_vertex;
  EdgeData<char> cut(surface, 0);
  for (const SurfaceLoop& loop : loops.loops)
    for (Index h : loop.halfedges) cut[HalfedgeMesh::edge(h)] = 1;
  const CutMesh compact = cut_along_edges(surface, cut);
  if (compact.mesh.boundary_loop_count() != 1 || compact.mesh.euler_characteristic() != 1) {
    out.reason = "the surface cut along its short loops is not a disk";
    return out;
  }
  const HalfedgeMesh& disk = compact.mesh;
  std::vector<Quad> halfedge_length(std::size_t(disk.halfedge_count()));
  for (Index h = 0; h < disk.halfedge_count(); ++h)
    halfedge_length[std::size_t(h)] = lengths[HalfedgeMesh::edge(compact.original_halfedge[std::size_t(h)])];
  const HyperbolicLayout layout = layout_hyperbolic_disk(disk, halfedge_length);
  for (const HyperboloidPoint& p : layout.hyperboloid)
    out.compact_reach = std::max(out.compact_reach, std::acosh(std::max(1.0, p.z())));
  out.compact_faces = int(disk.face_count());
  const std::vector<QuadFrame>& frame = layout.halfedge_frame;

  std::vector<Index> copy_of(std::size_t(surface.halfedge_count()), kInvalidIndex);  // its interior disk halfedge
  for (Index d = 0; d < disk.halfedge_count(); ++d)
    if (!disk.is_boundary_halfedge(d)) copy_of[std::size_t(compact.original_halfedge[std::size_t(d)])] = d;

  // 2. The cut's runs: maximal stretches of the disk's boundary glued to one stretch in reverse.
  // Crossing any edge of a run is one isometry; it is taken at the run's edge nearest the centre.
  const std::vector<Index> ring = boundary_loop_interior_halfedges(disk, 0);
  const std::size_t L = ring.size();
  std::vector<int> ring_index(std::size_t(disk.halfedge_count()), -1);
  for (std::size_t k = 0; k < L; ++k) ring_index[std::size_t(ring[k])] = int(k);
  std::vector<std::size_t> glued(L);
  for (std::size_t k = 0; k < L; ++k) {
    const Index other = copy_of[std::size_t(HalfedgeMesh::twin(compact.original_halfedge[std::size_t(ring[k])]))];
    if (other == kInvalidIndex || ring_index[std::size_t(other)] < 0) {
      out.reason = "the compact domain's boundary is not glued to itself";
      return out;
    }
    glued[k] = std::size_t(ring_index[std::size_t(other)]);
  }
  auto continues = [&](std::size_t k) { return glued[(k + 1) % L] == (glued[k] + L - 1) % L; };
  std::size_t first = 0;
  while (first < L && continues((first + L - 1) % L)) ++first;
  if (first == L) {
    out.reason = "the compact domain's boundary has no corner";
    return out;
  }
  std::vector<int> run_of(L, -1);
  std::vector<std::vector<std::size_t>> runs;
  for (std::size_t j = 0; j < L; ++j) {
    const std::size_t k = (first + j) % L;
    if (j == 0 || !continues((k + L - 1) % L)) runs.emplace_back();
    run_of[k] = int(runs.size()) - 1;
    runs.back().push_back(k);
  }
  out.crossing_runs = int(runs.size());
  QuadFrame half_turn;
  half_turn << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  // The frame the partner's copy of ring[k]'s twin should have: F[d] T(l) R(pi), as developed.
  auto adjacent_frame = [&](std::size_t k) -> QuadFrame {
    const Index d = ring[k];
    return frame[std::size_t(d)] * lorentz_translation_x(halfedge_length[std::size_t(d)]) * half_turn;
  };
  std::vector<QuadSu11> crossing(runs.size());
  std::vector<char> crossing_set(runs.size(), 0);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (crossing_set[r]) continue;
    std::size_t best = runs[r].front();
    for (std::size_t k : runs[r])
      if (frame[std::size_t(ring[k])](2, 2) < frame[std::size_t(ring[best])](2, 2)) best = k;
    // Carries the compact copy of the face across onto its place next to ring[best]'s face.
    const QuadFrame map = adjacent_frame(best) * lorentz_inverse(frame[std::size_t(ring[glued[best]])]);
    crossing[r] = su11_from_lorentz(map);
    const std::size_t partner = std::size_t(run_of[glued[best]]);
    crossing[partner] = inverse(crossing[r]);
    crossing_set[r] = crossing_set[partner] = 1;
    for (std::size_t k : runs[r]) {
      // In SU(1,1): the Lorentz product cancels from e^(2 reach) to O(1) (2e-16 at reach 11).
      const QuadSu11 local = inverse(su11_from_lorentz(adjacent_frame(k))) * crossing[r] *
                             su11_from_lorentz(frame[std::size_t(ring[glued[k]])]);
      out.max_crossing_mismatch = std::max(out.max_crossing_mismatch, displacement(local));
    }
  }
  // The crossing run of surface halfedge s (from face(s) into face(twin s)), or -1.
  auto run_across = [&](Index s) -> int {
    if (!cut[HalfedgeMesh::edge(s)]) return -1;
    return run_of[std::size_t(ring_index[std::size_t(copy_of[std::size_t(s)])])];
  };
  auto compact_frame = [&](Index canonical_halfedge) -> QuadSu11 {
    return su11_from_lorentz(
        frame[std::size_t(copy_of[std::size_t(domain.surface_halfedge[std::size_t(canonical_halfedge)])])]);
  };

  // 3. Each canonical face's word, breadth first within the canonical domain from `root`.
  const HalfedgeMesh& canonical = domain.disk;
  const Index face_count = canonical.face_count();
  std::vector<int> depth(static_cast<std::size_t>(face_count));
  auto walk = [&](Index root) {
    out.face_element.assign(std::size_t(face_count), QuadSu11{});
    std::fill(depth.begin(), depth.end(), -1);
    std::queue<Index> queue;
    depth[std::size_t(root)] = 0;
    queue.push(root);
    while (!queue.empty()) {
      const Index f = queue.front();
      queue.pop();
      Index h = canonical.face_halfedge(f);
      for (int c = 0; c < 3; ++c, h = canonical.next(h)) {
        const Index g = canonical.face(HalfedgeMesh::twin(h));
        if (g == kInvalidIndex || depth[std::size_t(g)] >= 0) continue;
        const int r = run_across(domain.surface_halfedge[std::size_t(h)]);
        out.face_element[std::size_t(g)] =
            r < 0 ? out.face_element[std::size_t(f)] : out.face_element[std::size_t(f)] * crossing[std::size_t(r)];
        depth[std::size_t(g)] = depth[std::size_t(f)] + (r < 0 ? 0 : 1);
        queue.push(g);
      }
    }
  };
  // A face's place: its first vertex in the compact layout, carried by its word.
  auto place = [&](Index f) -> QuadPoint {
    const Index d = copy_of[std::size_t(domain.surface_halfedge[std::size_t(canonical.face_halfedge(f))])];
    return lorentz_from_su11(out.face_element[std::size_t(f)]) * frame[std::size_t(d)].col(2);
  };
  walk(0);
  if (std::any_of(depth.begin(), depth.end(), [](int d) { return d < 0; })) {
    out.reason = "the canonical domain is not connected";
    return out;
  }
  {
    // Re-rooted at the face nearest the canonical domain's centre of mass: words then grow with
    // the distance from the centre, not from an extremity (twice as far).
    QuadPoint centre = QuadPoint::Zero();
    std::vector<QuadPoint> places(static_cast<std::size_t>(face_count));
    for (Index f = 0; f < face_count; ++f) centre += places[std::size_t(f)] = place(f);
    centre /= quad_sqrt(centre.z() * centre.z() - centre.x() * centre.x() - centre.y() * centre.y());
    Index root = 0;
    Quad nearest = std::numeric_limits<double>::infinity();
    for (Index f = 0; f < face_count; ++f) {
      const QuadPoint& p = places[std::size_t(f)];
      const Quad minus_dot = p.z() * centre.z() - p.x() * centre.x() - p.y() * centre.y();  // cosh of the distance
      if (minus_dot < nearest) nearest = minus_dot, root = f;
    }
    walk(root);
    out.placement.centre_face = root;
    // And placed with that centre at the origin (the compact layout's origin is the root's copy's
    // centre, not the canonical domain's), which shortens the reach everything is measured at.
    centre = QuadPoint::Zero();
    for (Index f = 0; f < face_count; ++f) centre += place(f);
    centre /= quad_sqrt(centre.z() * centre.z() - centre.x() * centre.x() - centre.y() * centre.y());
    const Quad planar = quad_sqrt(centre.x() * centre.x() + centre.y() * centre.y());
    if (planar > 0) {
      const QuadSu11 to_centre =
          inverse(translation_from_origin(acoshq(centre.z()), centre.x() / planar, centre.y() / planar));
      for (QuadSu11& w : out.face_element) w = to_centre * w;
    }
    for (Index f = 0; f < face_count; ++f) {
      out.canonical_reach = std::max(out.canonical_reach, double(acoshq(std::max(Quad(1), place(f).z()))));
      out.max_word_length = std::max(out.max_word_length, double(depth[std::size_t(f)]));
    }
  }

  // 4. Side maps T_X = w(face of X) . crossing . w(face of X^-1)^-1, kept as the pair
  // (w(face of X) . crossing, w(face of X^-1)). Products are formed so that each one multiplies
  // two words from the root and cancels at most e^reach (SU(1,1) entries ~e^(d/2)): a triple such
  // as C^-1 T C would cancel from e^(2 reach), more than quad holds on the domains this is for.
  struct Factored {
    QuadSu11 left, right;  // the map is left . right^-1
  };
  auto side_map_at = [&](const DomainSide& side, std::size_t k) -> Factored {
    const DomainSide& partner = domain.sides[std::size_t(side.partner)];
    const Index s = side.halfedges[k], p = partner.halfedges[side.halfedges.size() - 1 - k];
    const int r = run_across(domain.surface_halfedge[std::size_t(s)]);
    const QuadSu11& ws = out.face_element[std::size_t(canonical.face(s))];
    const QuadSu11& wp = out.face_element[std::size_t(canonical.face(p))];
    return {r < 0 ? ws : ws * crossing[std::size_t(r)], wp};
  };
  std::map<std::string, Factored> by_label;
  double side_mismatch = 0;
  for (const DomainSide& side : domain.sides) {
    const DomainSide& partner = domain.sides[std::size_t(side.partner)];
    const std::size_t n = side.halfedges.size();
    if (partner.halfedges.size() != n) {
      out.reason = "paired sides of different lengths";
      return out;
    }
    const Factored T = side_map_at(side, n / 2);
    for (std::size_t k = 0; k < n; ++k) {
      // T^-1 T_k in the frame F of the pair's partner halfedge p (word w_p):
      // F^-1 (w_p^-1 T.right) (T.left^-1 T_k.left) F, T_k.right being w_p.
      const Index p = partner.halfedges[n - 1 - k];
      const Factored Tk = side_map_at(side, k);
      const QuadSu11 F = compact_frame(p);
      const QuadSu11 local = inverse(F) * (inverse(Tk.right) * T.right) * (inverse(T.left) * Tk.left) * F;
      side_mismatch = std::max(side_mismatch, displacement(local));
    }
    out.side_maps.push_back(T.left * inverse(T.right));
    by_label[side.label] = T;
    out.placement.side_left.push_back(T.left);
    out.placement.side_right.push_back(T.right);
  }

  // 5. The group in fuchsian_group()'s convention, and the canonical relation in SU(1,1).
  FuchsianGroup& group = out.group;
  group.names = generator_names(genus);
  std::vector<Factored> generators;
  for (int i = 1; i <= genus; ++i)
    for (const std::string& label : {"a" + std::to_string(i) + "^-1", "b" + std::to_string(i)})
      generators.push_back(by_label.at(label));
  for (const Factored& g : generators) {
    group.quad_generators.push_back(lorentz_from_su11(g.left * inverse(g.right)));
    group.generators.push_back(group.quad_generators.back().cast<double>());
  }
  for (const QuadSu11& T : out.side_maps) {
    const QuadFrame m = lorentz_from_su11(T);
    group.side_maps.push_back(m.cast<double>());
    group.factored_side_maps.push_back({m, QuadFrame::Identity()});
  }
  group.max_side_mismatch = std::max(side_mismatch, out.max_crossing_mismatch);
  // The relation walked from corner to corner (fuchsian_group.cpp's relation_residual_on_domain
  // in local letters): each letter T, applied at corner C_from = w_from F_from, lands on the
  // corner C_to = w_to F_to nearest T's image, and contributes
  // L = F_to^-1 (w_to^-1 T.left) (T.right^-1 w_from) F_from, an O(1) matrix. The product of
  // the 4g letters is the relation's matrix conjugated by the starting corner; its residual is
  // taken at the best starting corner, as there.
  std::vector<QuadSu11> corner_word, corner_frame;
  for (const DomainSide& side : domain.sides) {
    const Index x = side.halfedges.front();
    corner_word.push_back(out.face_element[std::size_t(canonical.face(x))]);
    corner_frame.push_back(compact_frame(x));
  }
  std::vector<Factored> word;  // eta(g1 ... gn) = eta(gn) ... eta(g1): g1 acts first (group_word.hpp)
  for (int i = 0; i < genus; ++i) {
    const Factored &A = generators[std::size_t(2 * i)], &B = generators[std::size_t(2 * i + 1)];
    for (const Factored& m : {A, B, Factored{A.right, A.left}, Factored{B.right, B.left}}) word.push_back(m);
  }
  const std::size_t corners = corner_word.size();
  group.relation_residual = std::numeric_limits<double>::infinity();
  for (std::size_t first_corner = 0; first_corner < corners; ++first_corner) {
    std::size_t at = first_corner;
    QuadSu11 product;
    bool walked = true;
    for (const Factored& T : word) {
      const QuadSu11 leave = (inverse(T.right) * corner_word[at]) * corner_frame[at];
      double nearest = std::numeric_limits<double>::infinity();
      std::size_t to = corners;
      QuadSu11 local;
      for (std::size_t k = 0; k < corners; ++k) {
        const QuadSu11 candidate = inverse(corner_frame[k]) * (inverse(corner_word[k]) * T.left) * leave;
        const double d = double(2 * std::asinh(std::sqrt(static_cast<long double>(norm(candidate.b)))));
        if (d < nearest) nearest = d, to = k, local = candidate;
      }
      if (!(nearest < 1e-3)) {
        walked = false;
        break;
      }
      product = local * product;
      at = to;
    }
    if (walked && at == first_corner)
      group.relation_residual = std::min(group.relation_residual, displacement(product));
  }
  if (options.layout) {
    // Every canonical face where its word puts its compact copy: no development beyond the
    // compact domain's. The triangles are the compact layout's, so is their edge error.
    HyperbolicLayout& placed = out.canonical_layout;
    placed.halfedge_frame.assign(std::size_t(canonical.halfedge_count()), QuadFrame::Zero());
    for (Index x = 0; x < canonical.halfedge_count(); ++x)
      if (!canonical.is_boundary_halfedge(x))
        placed.halfedge_frame[std::size_t(x)] =
            lorentz_from_su11(out.face_element[std::size_t(canonical.face(x))] * compact_frame(x));
    out.placement.face_element = out.face_element;
    out.placement.compact_frame.assign(std::size_t(canonical.halfedge_count()), QuadFrame::Zero());
    for (Index x = 0; x < canonical.halfedge_count(); ++x)
      if (!canonical.is_boundary_halfedge(x))
        out.placement.compact_frame[std::size_t(x)] =
            frame[std::size_t(copy_of[std::size_t(domain.surface_halfedge[std::size_t(x)])])];
    for (const QuadPoint& p : vertex_positions(canonical, placed.halfedge_frame)) {
      placed.hyperboloid.push_back(p.cast<double>());
      placed.poincare.push_back(hyperboloid_to_poincare(placed.hyperboloid.back()));
    }
    placed.max_relative_edge_error = layout.max_relative_edge_error;
  }
  out.ok = true;
  out.seconds = clock.seconds();
  return out;
}

Outcome WordGroup::outcome() const {
  return ok ? Outcome::success() : Outcome::failure(Status::Failed, "word group: " + reason);
}

}  // namespace erlangen
