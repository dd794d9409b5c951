#include "erlangen/structure/atlas.hpp"

#include "erlangen/structure/word_group.hpp"

#include <algorithm>
#include <tuple>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace erlangen {

Eigen::Vector3d klein_homogeneous(const HyperboloidPoint& p) {
  return Eigen::Vector3d(p.x() / p.z(), p.y() / p.z(), 1.0);
}

namespace {

// Chart coordinates and transitions are computed in quadruple precision from the layout's frames
// and the group's quadruple-precision generators, and rounded once: a generator's entries grow
// like e^(2 reach), and a double word matrix applied to a double point far out keeps no digits.
QuadPoint on_hyperboloid(QuadPoint p) { return p / quad_sqrt(p.z() * p.z() - p.x() * p.x() - p.y() * p.y()); }

// Hyperbolic distance from the Minkowski chord, <a - b, a - b> = 4 sinh^2(d / 2), formed in
// quadruple precision (accurate for the nearby points it is used on).
double chord_distance(const QuadPoint& a, const QuadPoint& b) {
  const QuadPoint c = a - b;
  const long double chord2 = static_cast<long double>(c.x() * c.x() + c.y() * c.y() - c.z() * c.z());
  return double(2 * std::asinh(std::sqrt(std::max(chord2, 0.0L)) / 2));
}

// Two positions of one vertex in a chart are the same lift when closer than this (hyperbolic
// distance): far above the layout's error (~1e-10), far below any edge.
constexpr double kSeamTolerance = 1e-6;

// Hop distances on the surface (the disk's vertices identified along the seams) from `sources`.
std::vector<int> hop_distance(const std::vector<std::vector<Index>>& neighbours, const std::vector<Index>& sources) {
  std::vector<int> distance(neighbours.size(), std::numeric_limits<int>::max());
  std::vector<Index> queue;
  for (Index v : sources)
    if (distance[std::size_t(v)] != 0) {
      distance[std::size_t(v)] = 0;
      queue.push_back(v);
    }
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (Index w : neighbours[std::size_t(queue[q])])
      if (distance[std::size_t(w)] == std::numeric_limits<int>::max()) {
        distance[std::size_t(w)] = distance[std::size_t(queue[q])] + 1;
        queue.push_back(w);
      }
  return distance;
}

// The inverse of a matrix by cofactors; only for well-conditioned ones (see LeftQuotient).
QuadFrame cofactor_inverse(const QuadFrame& m) {
  QuadFrame adjugate;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      adjugate(j, i) = m(i1, j1) * m(i2, j2) - m(i1, j2) * m(i2, j1);
    }
  return adjugate / (m.row(0) * adjugate.col(0))(0, 0);
}

// A^-1 X for a frame A of the layout (or one built from them) and X near it. A frame developed in
// long double lies in O(2,1) only to |F^T J F - J| ~ eps e^(2d) unless it is projected onto the
// group (lorentz_projected), J A^T J X is then off by that much, and a chart's walk multiplies
// hundreds of such quotients along a seam: its faces drift from the layout face by face, far
// beyond the sides' own mismatch. The exact A^-1 = (J A^T J A)^-1 J A^T J makes the walk's
// quotients telescope (F_a^-1 F_b F_b^-1 F_c = F_a^-1 F_c), so a walked face lands where the layout
// (times a side map) puts it. Formed this way, not by A's cofactors: J A^T J A is I + O(|A^T J A - J|)
// and inverts to eps, where A's 2x2 minors cancel from e^(2d) to e^d and would cost ~eps e^(3d)
// instead of the quotient's eps e^(2d) (at d = 26, genus 6, that is O(1) even in quad). On
// projected frames a plain lorentz_inverse does as well; this stays for frames that reach the
// atlas off the group all the same (FramesSlightlyOffTheLorentzGroupKeepTheCharts).
struct LeftQuotient {
  QuadFrame lorentz, correction;  // A^-1 X = correction (lorentz X)
  explicit LeftQuotient(const QuadFrame& A) : lorentz(lorentz_inverse(A)), correction(cofactor_inverse(lorentz * A)) {}
  QuadFrame operator()(const QuadFrame& X) const { return correction * (lorentz * X); }
  QuadPoint operator()(const QuadPoint& x) const { return correction * (lorentz * x); }
  QuadFrame inverse() const { return correction * lorentz; }
};

// What hyperbolic_atlas keeps of a chart beyond AtlasChart, in quadruple precision: its
// coordinates, and the chart's frame of the first halfedge of each face placed by a non-empty
// word (for the empty word it is origin^-1 times the layout's frame).
struct ChartPlacement {
  std::vector<QuadPoint> coordinates;          // per entry of AtlasChart::vertices
  std::unordered_map<Index, QuadFrame> frame;  // faces with a non-empty word (every face when factored)
  QuadFrame origin_inverse = QuadFrame::Identity();
  bool recentred = false;
  // From a WordPlacement: the chart frame of face f is lorentz(origin_compact^-1 element[f]
  // su11(compact frame of f)), and each vertex's coordinate came from the corner at the tail of
  // source_halfedge (per entry of AtlasChart::vertices), so that quotients of two chart frames
  // and a vertex's coordinate in a face's frame are formed from O(1) factors.
  bool factored = false;
  std::unordered_map<Index, QuadSu11> element;
  QuadSu11 origin_compact;
  std::vector<Index> source_halfedge;
};

QuadSu11 compact_element(const WordPlacement& wp, Index h) {
  return su11_from_lorentz(wp.compact_frame[std::size_t(h)]);
}

// The corner at the tail of h in the frame of its face's first halfedge (compact frames: O(1)).
QuadPoint corner_in_face(const WordPlacement& wp, const HalfedgeMesh& disk, Index h) {
  return lorentz_inverse(wp.compact_frame[std::size_t(disk.face_halfedge(disk.face(h)))]) *
         wp.compact_frame[std::size_t(h)].col(2);
}

// Q_a^-1 Q_b for two faces of one factored chart: k_a^-1 (g_a^-1 g_b) k_b.
QuadFrame frame_quotient(const ChartPlacement& chart, const WordPlacement& wp, const HalfedgeMesh& disk, Index a,
                         Index b) {
  const QuadSu11 g = inverse(chart.element.at(a)) * chart.element.at(b);
  return lorentz_from_su11(inverse(compact_element(wp, disk.face_halfedge(a))) * g *
                           compact_element(wp, disk.face_halfedge(b)));
}

// The chart's frame of f's first halfedge.
QuadFrame chart_frame(const ChartPlacement& chart, const std::vector<QuadFrame>& F, const HalfedgeMesh& disk, Index f,
                      const GroupWord& word) {
  const QuadFrame& layout_frame = F[std::size_t(disk.face_halfedge(f))];
  if (!word.empty() || chart.factored) return chart.frame.at(f);
  return chart.recentred ? QuadFrame(chart.origin_inverse * layout_frame) : layout_frame;
}

// A chart's faces are the faces touching its core vertices (surface vertices), placed by a
// breadth-first walk across their edges: across an interior edge of the disk the placement is
// kept, across side k's seam it gains T_{side k} (the neighbour lies beyond the partner side).
// A face is taken only where its vertices land on the positions the chart already gives them:
// where the walk comes round a loop of the surface to where it started (a chart near two seams
// that meet at the base vertex can), the face is left out rather than given a second lift, so
// every chart is single-valued by construction; faces left out are covered by other charts (the
// atlas checks).
//
// Faces placed by a non-empty word get their coordinates from the chart's frame of one of their
// halfedges, carried along the walk by local matrices (F_f^-1 F_g across an edge, and the
// factored side map across a seam), not from eta(word) applied to the layout: the word's matrix
// is a product of generators with entries ~e^(2 reach), and a 4-5-letter word carrying a far
// corner onto a near one cancels from ~e^(10 reach) to O(e^reach), more than even quadruple
// precision holds. The walk's matrices are
// quotients of two frames, which keep ~eps e^(2 reach) (core/quad.hpp).
// Which faces of the core a chart's walk takes: every one (restarting at faces it did not reach,
// placed by the empty word like the root), or only those reached from the root. A patch takes
// its root's piece only: the pieces of its core lie where the domain puts them, which on a
// far-reaching domain can be farther from the patch's origin than its Klein coordinates resolve
// even in quad; the faces it leaves start patches of their own.
enum class ChartWalk { EveryCoreFace, RootPiece };

AtlasChart build_chart(const std::string& name, const std::vector<char>& core, const FundamentalDomain& domain,
                       const std::vector<QuadPoint>& layout, const std::vector<QuadFrame>& F,
                       const FuchsianGroup& group, const std::vector<Index>& glued, const std::vector<int>& glued_side,
                       std::size_t surface_vertices, Index first_root, bool recentre, const WordPlacement* wp,
                       ChartPlacement& placement, ChartWalk walk = ChartWalk::EveryCoreFace) {
  const HalfedgeMesh& disk = domain.disk;
  const std::vector<FactoredSideMap>& side_maps = group.factored_side_maps;
  AtlasChart chart;
  chart.name = name;
  chart.origin = recentre ? F[std::size_t(disk.face_halfedge(first_root))] : QuadFrame::Identity();
  std::vector<char> member(std::size_t(disk.face_count()), 0), placed(std::size_t(disk.face_count()), 0);
  for (Index f = 0; f < disk.face_count(); ++f)
    for (Index v : disk.face_vertices(f))
      member[std::size_t(f)] |= core[std::size_t(domain.surface_vertex[std::size_t(v)])];
  std::vector<QuadPoint> at(surface_vertices);
  std::vector<char> known(surface_vertices, 0);
  placement.frame.clear();
  placement.origin_inverse = lorentz_inverse(chart.origin);
  placement.recentred = recentre;
  placement.factored = wp != nullptr;
  placement.element.clear();
  if (wp) placement.origin_compact = compact_element(*wp, disk.face_halfedge(first_root));
  std::vector<Index> source(surface_vertices, kInvalidIndex);
  // The factored chart frame of f with chart element g (see ChartPlacement).
  auto factored_frame = [&](Index f, const QuadSu11& g) -> QuadFrame {
    return lorentz_from_su11(inverse(placement.origin_compact) * g * compact_element(*wp, disk.face_halfedge(f)));
  };  // Faces of the empty word take origin^-1 times the layout's coordinates (in "interior", which
  // is not re-centred, the layout's as they are: most faces, no quadruple-precision products).
  // Faces of other words are placed by `frame`, the chart's frame of their first halfedge.
  // Returns whether f was placed (not when that would move one of its vertices).
  auto place = [&](Index f, const GroupWord& word, const QuadFrame& frame, const QuadSu11& element) -> bool {
    Index t[3], corner_halfedge[3];
    for (Index h = disk.face_halfedge(f), c = 0; c < 3; ++c, h = disk.next(h))
      t[c] = disk.tail(h), corner_halfedge[c] = h;
    QuadPoint p[3];
    std::optional<LeftQuotient> in_face_frame;  // f's first frame's inverse, for faces it places
    if (!wp && !word.empty()) in_face_frame.emplace(F[std::size_t(disk.face_halfedge(f))]);
    for (int c = 0; c < 3; ++c) {
      const QuadPoint& x = layout[std::size_t(t[c])];
      if (wp) p[c] = on_hyperboloid(frame * corner_in_face(*wp, disk, corner_halfedge[c]));
      else if (!word.empty()) p[c] = on_hyperboloid(frame * (*in_face_frame)(x));
      else p[c] = recentre ? QuadPoint(placement.origin_inverse * x) : x;
      const std::size_t s = std::size_t(domain.surface_vertex[std::size_t(t[c])]);
      // (The same layout point by the same placement gives the same bits: most faces.)
      if (known[s] && at[s] != p[c] && chord_distance(at[s], p[c]) > kSeamTolerance) return false;
    }
    for (int c = 0; c < 3; ++c) {
      const std::size_t s = std::size_t(domain.surface_vertex[std::size_t(t[c])]);
      if (known[s] && at[s] != p[c]) chart.seam_mismatch = std::max(chart.seam_mismatch, chord_distance(at[s], p[c]));
      else at[s] = p[c], known[s] = 1, source[s] = corner_halfedge[c];
    }
    placed[std::size_t(f)] = 1;
    chart.faces.push_back(f);
    chart.face_words.push_back(word);
    if (!word.empty() || wp) placement.frame.emplace(f, frame);
    if (wp) placement.element.emplace(f, element);
    return true;
  };
  auto frame_of = [&](Index f, const GroupWord& word) -> QuadFrame { return chart_frame(placement, F, disk, f, word); };
  // The walk starts at `first_root` (the chart's origin), then (EveryCoreFace) at any member face
  // it did not reach.
  const Index last_root = walk == ChartWalk::EveryCoreFace ? disk.face_count() : 0;
  for (Index r = -1; r < last_root; ++r) {
    const Index root = r < 0 ? first_root : r;
    if (!member[std::size_t(root)] || placed[std::size_t(root)]) continue;
    // Factored: the root's element relative to the chart's first root, w_first^-1 w_root.
    const QuadSu11 root_element =
        wp ? inverse(wp->face_element[std::size_t(first_root)]) * wp->face_element[std::size_t(root)] : QuadSu11{};
    if (!place(root, {}, wp ? factored_frame(root, root_element) : QuadFrame::Identity(), root_element)) continue;
    for (std::size_t q = chart.faces.size() - 1; q < chart.faces.size(); ++q) {
      const Index f = chart.faces[q];
      const GroupWord word_f = chart.face_words[q];
      Index h = disk.face_halfedge(f);
      for (int c = 0; c < 3; ++c, h = disk.next(h)) {
        const bool seam = glued[std::size_t(h)] != kInvalidIndex;
        const Index g = seam ? disk.face(glued[std::size_t(h)]) : disk.face(HalfedgeMesh::twin(h));
        if (g == kInvalidIndex || !member[std::size_t(g)] || placed[std::size_t(g)]) continue;
        const int side = seam ? glued_side[std::size_t(h)] : -1;
        const GroupWord word = seam ? product({side_map_word(domain, group, side), word_f}) : word_f;
        QuadFrame frame = QuadFrame::Identity();
        QuadSu11 element;
        if (wp) {
          // g_g = g_f (w_f^-1 w_g), or g_f (w_f^-1 T.left)(T.right^-1 w_g) across a seam: the
          // factors cancel to O(1) from ~e^(reach / 2) each, not from a far frame's e^reach.
          const QuadSu11 &wf = wp->face_element[std::size_t(f)], &wg = wp->face_element[std::size_t(g)];
          const QuadSu11 step = seam ? QuadSu11((inverse(wf) * wp->side_left[std::size_t(side)]) *
                                                (inverse(wp->side_right[std::size_t(side)]) * wg))
                                     : QuadSu11(inverse(wf) * wg);
          element = placement.element.at(f) * step;
          frame = factored_frame(g, element);
        } else if (!word.empty()) {
          // The chart's frame of g's first halfedge: the placement P_f = frame_f F_f^-1 (times
          // T_side across a seam) applied to F_g, grouped into products of two frames each.
          const QuadFrame& Fg = F[std::size_t(disk.face_halfedge(g))];
          if (seam) {
            const FactoredSideMap& T = side_maps[std::size_t(side)];
            frame = (frame_of(f, word_f) * LeftQuotient(F[std::size_t(disk.face_halfedge(f))])(T.to)) *
                    LeftQuotient(T.from)(Fg);
          } else {
            frame = frame_of(f, word_f) * LeftQuotient(F[std::size_t(disk.face_halfedge(f))])(Fg);
          }
        }
        place(g, word, frame, element);
      }
    }
  }
  for (std::size_t v = 0; v < surface_vertices; ++v)
    if (known[v]) {
      chart.vertices.push_back(Index(v));
      chart.coordinates.push_back(at[v].cast<double>());
      placement.coordinates.push_back(at[v]);
      placement.source_halfedge.push_back(source[v]);
    }
  chart.min_signed_area = std::numeric_limits<double>::infinity();
  for (Index f : chart.faces) {
    const Triangle t = disk.face_vertices(f);
    // In quadruple precision: a face at distance d from the chart's origin spans ~e^(-2d) in the
    // Klein disk, below double's resolution of its coordinates beyond d ~ 17 (patch charts that
    // restart their walk far from their origin).
    Eigen::Matrix<Quad, 2, 1> k[3];
    for (int c = 0; c < 3; ++c) {
      const QuadPoint& x = at[std::size_t(domain.surface_vertex[std::size_t(t[c])])];
      k[c] = Eigen::Matrix<Quad, 2, 1>(x.x() / x.z(), x.y() / x.z());
    }
    const Eigen::Matrix<Quad, 2, 1> e1 = k[1] - k[0], e2 = k[2] - k[0];
    chart.min_signed_area = std::min(chart.min_signed_area, double((e1.x() * e2.y() - e1.y() * e2.x()) / 2));
  }
  chart.injective = chart.min_signed_area > 0;
  return chart;
}

}  // namespace

HyperbolicAtlas hyperbolic_atlas(const FundamentalDomain& domain, const HyperbolicLayout& hyperbolic_layout,
                                 const FuchsianGroup& group, const WordPlacement* wp) {
  const HalfedgeMesh& disk = domain.disk;
  const std::vector<QuadFrame>& F = hyperbolic_layout.halfedge_frame;
  const std::vector<QuadPoint> layout = vertex_positions(disk, F);
  Index surface_vertices = 0;
  for (Index s : domain.surface_vertex) surface_vertices = std::max(surface_vertices, s + 1);
  const std::size_t nv = static_cast<std::size_t>(surface_vertices);
  // The surface's vertex adjacency, from the disk's edges.
  std::vector<std::vector<Index>> neighbours(nv);
  for (Index h = 0; h < disk.halfedge_count(); ++h)
    neighbours[std::size_t(domain.surface_vertex[std::size_t(disk.tail(h))])].push_back(
        domain.surface_vertex[std::size_t(disk.head(h))]);
  // Seams: side k's halfedge i is glued to the partner's halfedge n - 1 - i (the partner runs
  // the other way round the disk).
  std::vector<Index> glued(std::size_t(disk.halfedge_count()), kInvalidIndex);
  std::vector<int> glued_side(std::size_t(disk.halfedge_count()), -1);
  const std::size_t n = domain.sides.size();
  const Index base_vertex = domain.surface_vertex[std::size_t(disk.tail(domain.sides[0].halfedges[0]))];
  std::vector<std::vector<Index>> seam_vertices(n);  // per side pair (indexed by its X side): inner vertices
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<Index>& hs = domain.sides[k].halfedges;
    const std::vector<Index>& ps = domain.sides[std::size_t(domain.sides[k].partner)].halfedges;
    const std::size_t pair = domain.sides[k].reversed ? std::size_t(domain.sides[k].partner) : k;
    for (std::size_t i = 0; i < hs.size(); ++i) {
      glued[std::size_t(hs[i])] = ps[ps.size() - 1 - i];
      glued_side[std::size_t(hs[i])] = int(k);
      if (i > 0) seam_vertices[pair].push_back(domain.surface_vertex[std::size_t(disk.tail(hs[i]))]);
    }
  }
  const std::vector<int> from_base = hop_distance(neighbours, {base_vertex});
  std::vector<std::vector<int>> from_seam(n);
  std::vector<int> from_cut = from_base;
  for (std::size_t k = 0; k < n; ++k)
    if (!domain.sides[k].reversed) {
      from_seam[k] = hop_distance(neighbours, seam_vertices[k]);
      for (std::size_t v = 0; v < nv; ++v) from_cut[v] = std::min(from_cut[v], from_seam[k][v]);
    }

  // Core vertices: the base-point chart takes the vertices within `base_radius` edges of the
  // base vertex, a side chart those within one edge of its seam and farther from the base
  // vertex, the interior chart those at least two edges from the cut. Every vertex is in a core,
  // and a chart holds the faces touching its core, so every face is in a chart unless a chart
  // left it out because its walk came round a loop. That happens to a side chart when its seam's
  // two ends run close together away from the base vertex (the strip round the seam closes up
  // into an annulus); a larger ball round the base vertex cuts the annulus, so the radius is
  // doubled from 2 to kMaxBaseRadius until every face is covered. Faces still left out (seen on
  // genus >= 3, where seams run side by side for long stretches) get extra "patch" charts: the
  // faces touching their vertices, walked from the first such face.
  constexpr int kMaxBaseRadius = 8;
  std::vector<char> core(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) core[v] = from_cut[v] >= 2;
  std::vector<ChartPlacement> placements(1);
  const AtlasChart interior = build_chart("interior", core, domain, layout, F, group, glued, glued_side, nv,
                                          wp ? wp->centre_face : 0, wp != nullptr, wp, placements[0]);
  const ChartPlacement interior_placement = placements[0];
  HyperbolicAtlas atlas;
  std::vector<char> covered;
  for (int base_radius = 2; base_radius <= kMaxBaseRadius; base_radius *= 2) {
    atlas = HyperbolicAtlas{};
    atlas.base_radius = base_radius;
    atlas.charts.push_back(interior);
    placements.assign(1, interior_placement);
    for (std::size_t k = 0; k < n; ++k) {
      if (domain.sides[k].reversed) continue;
      for (std::size_t v = 0; v < nv; ++v) core[v] = from_base[v] > base_radius && from_seam[k][v] <= 1;
      const std::vector<Index>& hs = domain.sides[k].halfedges;
      placements.emplace_back();
      atlas.charts.push_back(build_chart("side " + domain.sides[k].label, core, domain, layout, F, group, glued,
                                         glued_side, nv, disk.face(hs[hs.size() / 2]), true, wp, placements.back()));
    }
    for (std::size_t v = 0; v < nv; ++v) core[v] = from_base[v] <= base_radius;
    placements.emplace_back();
    atlas.charts.push_back(build_chart("base point", core, domain, layout, F, group, glued, glued_side, nv,
                                       disk.face(domain.sides[0].halfedges[0]), true, wp, placements.back()));
    covered.assign(std::size_t(disk.face_count()), 0);
    atlas.all_injective = true;
    for (const AtlasChart& c : atlas.charts) {
      for (Index f : c.faces) covered[std::size_t(f)] = 1;
      atlas.all_injective = atlas.all_injective && c.injective;
    }
    atlas.uncovered_faces = std::size_t(std::count(covered.begin(), covered.end(), 0));
    atlas.covers_every_face = atlas.uncovered_faces == 0;
    if (atlas.covers_every_face) break;
  }
  while (true) {
    const auto first = std::find(covered.begin(), covered.end(), 0);
    if (first == covered.end()) break;
    // Only the uncovered faces near the first one: all of them in one patch spread it over the
    // whole domain, far from its origin, where its transitions lose their digits; the rest start
    // patches of their own.
    constexpr int kPatchHops = 16;
    const Index root = Index(first - covered.begin());
    std::vector<Index> root_vertices;
    for (Index v : disk.face_vertices(root)) root_vertices.push_back(domain.surface_vertex[std::size_t(v)]);
    const std::vector<int> from_root = hop_distance(neighbours, root_vertices);
    std::fill(core.begin(), core.end(), 0);
    for (Index f = 0; f < disk.face_count(); ++f)
      if (!covered[std::size_t(f)])
        for (Index v : disk.face_vertices(f)) {
          const std::size_t sv = std::size_t(domain.surface_vertex[std::size_t(v)]);
          if (from_root[sv] <= kPatchHops) core[sv] = 1;
        }
    placements.emplace_back();
    atlas.charts.push_back(build_chart("patch " + std::to_string(++atlas.patches), core, domain, layout, F, group,
                                       glued, glued_side, nv, root, true, wp, placements.back(), ChartWalk::RootPiece));
    for (Index f : atlas.charts.back().faces) covered[std::size_t(f)] = 1;
    atlas.all_injective = atlas.all_injective && atlas.charts.back().injective;
  }
  atlas.covers_every_face = std::find(covered.begin(), covered.end(), 0) == covered.end();
  atlas.word_placement = wp != nullptr;

  // Transitions: per pair of charts, the shared faces grouped by the group element relating the
  // two placements; every vertex of the shared faces is checked with the charts' own coordinates.
  // The pairs come from the charts holding each face (a face lies in a few charts), so the work
  // grows with the charts' sizes, not with the pairs of charts times the faces (4g + 2 charts
  // and more at genus g).
  std::vector<std::vector<std::pair<std::size_t, int>>> holders(std::size_t(disk.face_count()));
  for (std::size_t c = 0; c < atlas.charts.size(); ++c)
    for (std::size_t s = 0; s < atlas.charts[c].faces.size(); ++s)
      holders[std::size_t(atlas.charts[c].faces[s])].emplace_back(c, int(s));
  for (std::size_t i = 0; i < atlas.charts.size(); ++i) {
    const AtlasChart& ci = atlas.charts[i];
    // j -> word -> the shared faces (their entries in ci), in ci's order.
    std::map<std::size_t, std::map<GroupWord, std::vector<std::size_t>>> shared;
    for (std::size_t s = 0; s < ci.faces.size(); ++s)
      for (const auto& [j, t] : holders[std::size_t(ci.faces[s])])
        if (j > i)
          shared[j][product({inverse(ci.face_words[s]), atlas.charts[j].face_words[std::size_t(t)]})].push_back(s);
    for (const auto& [j, pieces] : shared) {
      const AtlasChart& cj = atlas.charts[j];
      auto in_j = [&](Index f) -> std::size_t {  // f's entry in cj (f is a shared face)
        for (const auto& [c, t] : holders[std::size_t(f)])
          if (c == j) return std::size_t(t);
        return 0;
      };
      const ChartPlacement &pi = placements[i], &pj = placements[j];
      auto coordinate = [&](const AtlasChart& c, const ChartPlacement& pc, Index v) -> const QuadPoint& {
        return pc
            .coordinates[std::size_t(std::lower_bound(c.vertices.begin(), c.vertices.end(), v) - c.vertices.begin())];
      };
      for (const auto& piece : pieces) {
        // Named references, not a structured binding: the lambdas below use `faces`, and clang
        // before 16 cannot capture a structured binding (scripts/tsan.sh builds with clang 14).
        const GroupWord& word = piece.first;
        const std::vector<std::size_t>& faces = piece.second;
        AtlasTransition tr;
        tr.from = int(i);
        tr.to = int(j);
        tr.word = word;
        tr.shared_faces = faces.size();
        std::vector<Index> vertices;
        for (std::size_t k : faces)
          for (Index v : disk.face_vertices(ci.faces[k])) vertices.push_back(domain.surface_vertex[std::size_t(v)]);
        std::sort(vertices.begin(), vertices.end());
        vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
        tr.shared_vertices = vertices.size();
        // Two computations of origin_j^-1 eta(word) origin_i: from the two charts' frames of one
        // shared face, Q_j Q_i^-1 (one product of two frames), and multiplied out of the
        // generators. The first keeps ~eps e^(2 reach) where the second cancels from ~e^(2 reach)
        // per letter (genus >= 5, see build_chart). The second can still be the better one when
        // the charts' frames are slightly off O(2,1) (see LeftQuotient). Each is checked on every
        // shared vertex and the better one kept.
        const std::size_t s0 = faces.front();
        const Index f0 = ci.faces[s0];
        const QuadFrame Qi0 = chart_frame(pi, F, disk, f0, ci.face_words[s0]);
        const QuadFrame Qj0 = chart_frame(pj, F, disk, f0, cj.face_words[in_j(f0)]);
        const QuadFrame candidates[2] = {Qj0 * LeftQuotient(Qi0).inverse(),
                                         lorentz_inverse(cj.origin) * quad_word_matrix(group, word) * ci.origin};
        // Each shared vertex is checked as dist(M z_i, z_j) in chart j's coordinates. M has
        // entries up to e^(2 reach), and its product with a point far from the chart's origin
        // rounds to eps e^(3 reach), far above what the frames agree to, so a residual above
        // kDirectResidual is measured again in the frames
        // of a shared face at the vertex, Q_i and Q_j: dist((Q_j^-1 M Q_i)(Q_i^-1 z_i), Q_j^-1 z_j),
        // the same distance; for the first candidate Q_j^-1 M Q_i = (Q_j^-1 Q_j0)(Q_i0^-1 Q_i),
        // quotients of frames of one chart. The Klein residual stays in chart j's coordinates,
        // the point mapped as Q_j(...). The direct check alone keeps near domains fast, however
        // many faces they have.
        constexpr double kDirectResidual = 1e-11;
        auto direct_residuals = [&](const QuadFrame& M) -> std::pair<double, double> {
          double residual = 0, klein_residual = 0;
          for (Index v : vertices) {
            // The charts' quadruple-precision coordinates (their double rounding is AtlasChart's).
            const QuadPoint& zi = coordinate(ci, pi, v);
            const QuadPoint& zj = coordinate(cj, pj, v);
            const QuadPoint mapped = on_hyperboloid(M * zi);
            const double d = chord_distance(mapped, on_hyperboloid(zj));
            residual = std::isfinite(d) ? std::max(residual, d) : std::numeric_limits<double>::infinity();
            const QuadPoint k = M * QuadPoint(zi.x() / zi.z(), zi.y() / zi.z(), 1);
            const Eigen::Vector2d dk(double(k.x() / k.z() - zj.x() / zj.z()), double(k.y() / k.z() - zj.y() / zj.z()));
            klein_residual = std::max(klein_residual, dk.norm());
          }
          return {residual, klein_residual};
        };
        auto local_residuals = [&](int c) -> std::pair<double, double> {
          double residual = 0, klein_residual = 0;
          if (wp) {
            // Factored charts: Q_j^-1 M Q_i = (Q_j^-1 Q_j0)(Q_i0^-1 Q_i) and chart i's coordinate
            // of a corner in f's frame, Q_i^-1 z_i = (Q_i^-1 Q_src) (the corner in its source
            // face's frame), all from O(1) factors; mapped back by Q_j and compared with z_j.
            for (std::size_t s : faces) {
              const Index f = ci.faces[s];
              const QuadFrame local = frame_quotient(pj, *wp, disk, f, f0) * frame_quotient(pi, *wp, disk, f0, f);
              const QuadFrame& Qj = pj.frame.at(f);
              Index h = disk.face_halfedge(f);
              for (int k = 0; k < 3; ++k, h = disk.next(h)) {
                const Index v = domain.surface_vertex[std::size_t(disk.tail(h))];
                const std::size_t at_i =
                    std::size_t(std::lower_bound(ci.vertices.begin(), ci.vertices.end(), v) - ci.vertices.begin());
                const Index src = pi.source_halfedge[at_i];
                const QuadPoint zi_local =
                    frame_quotient(pi, *wp, disk, f, disk.face(src)) * corner_in_face(*wp, disk, src);
                const QuadPoint& zj = coordinate(cj, pj, v);
                const QuadPoint kj = Qj * (local * zi_local);
                const double d = chord_distance(on_hyperboloid(kj), on_hyperboloid(zj));
                residual = std::isfinite(d) ? std::max(residual, d) : std::numeric_limits<double>::infinity();
                const Eigen::Vector2d dk(double(kj.x() / kj.z() - zj.x() / zj.z()),
                                         double(kj.y() / kj.z() - zj.y() / zj.z()));
                klein_residual = std::max(klein_residual, dk.norm());
              }
            }
            return {residual, klein_residual};
          }
          for (std::size_t s : faces) {
            const Index f = ci.faces[s];
            const QuadFrame Qi = chart_frame(pi, F, disk, f, ci.face_words[s]);
            const QuadFrame Qj = chart_frame(pj, F, disk, f, cj.face_words[in_j(f)]);
            const QuadFrame local = c == 0 ? QuadFrame(LeftQuotient(Qj)(Qj0) * LeftQuotient(Qi0)(Qi))
                                           : LeftQuotient(Qj)(QuadFrame(candidates[1] * Qi));
            const LeftQuotient from_Qi(Qi);
            for (Index corner : disk.face_vertices(f)) {
              const Index v = domain.surface_vertex[std::size_t(corner)];
              const QuadPoint& zi = coordinate(ci, pi, v);
              const QuadPoint& zj = coordinate(cj, pj, v);
              // Mapped back into chart j's coordinates by Q_j (entries ~e^(chart extent), not
              // e^(2 reach)) and compared with z_j there: compared in Q_j's frame instead, a
              // transition and a frame that are wrong together (long words) would read 0 however
              // wrong they are.
              const QuadPoint mapped_local = local * from_Qi(zi);
              const QuadPoint k = Qj * mapped_local;
              const double d = chord_distance(on_hyperboloid(k), on_hyperboloid(zj));
              residual = std::isfinite(d) ? std::max(residual, d) : std::numeric_limits<double>::infinity();
              const Eigen::Vector2d dk(double(k.x() / k.z() - zj.x() / zj.z()),
                                       double(k.y() / k.z() - zj.y() / zj.z()));
              klein_residual = std::max(klein_residual, dk.norm());
            }
          }
          return {residual, klein_residual};
        };
        // Factored charts keep the frames' candidate only: the word's product cancels far out.
        for (int c = 0; c < (wp ? 1 : 2); ++c) {
          // Factored charts are measured locally only: M z_i far out rounds to eps e^(2 reach)
          // of noise, which can pass kDirectResidual without meaning anything.
          auto [residual, klein_residual] = wp ? std::pair<double, double>{1, 1} : direct_residuals(candidates[c]);
          if (!(std::max(residual, klein_residual) <= kDirectResidual))
            std::tie(residual, klein_residual) = local_residuals(c);
          // The better candidate by both residuals (a word product that lost its digits can
          // still have a small hyperbolic residual).
          if (c == 0 || std::max(residual, klein_residual) < std::max(tr.residual, tr.klein_residual)) {
            tr.quad_map = candidates[c];
            tr.residual = residual;
            tr.klein_residual = klein_residual;
          }
        }
        tr.map = tr.quad_map.cast<double>();
        atlas.max_transition_residual = std::max(atlas.max_transition_residual, tr.residual);
        atlas.max_klein_transition_residual = std::max(atlas.max_klein_transition_residual, tr.klein_residual);
        atlas.transitions.push_back(std::move(tr));
      }
    }
  }
  return atlas;
}

Outcome HyperbolicAtlas::outcome(double max_residual_allowed) const {
  const double residual = max_residual();
  if (all_injective && covers_every_face && residual <= max_residual_allowed) return Outcome::success();
  return Outcome::failure(
      Status::PrecisionLost,
      "the atlas lost precision: " + std::string(!covers_every_face ? "its charts miss faces"
                                                 : !all_injective   ? "a chart folds over itself"
                                                                  : "transitions miss by " + std::to_string(residual)));
}

}  // namespace erlangen
