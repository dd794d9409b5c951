#include "erlangen/topology/canonical_basis.hpp"

#include "erlangen/mesh/surgery.hpp"
#include "erlangen/topology/basis_check.hpp"
#include "mesh_dijkstra.hpp"
#include "tutte_chord.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace erlangen {

std::vector<std::string> generator_names(int genus) {
  std::vector<std::string> names;
  for (int i = 1; i <= genus; ++i) {
    names.push_back("a" + std::to_string(i));
    names.push_back("b" + std::to_string(i));
  }
  return names;
}

std::string relation_string(int genus) {
  std::string s;
  for (int i = 1; i <= genus; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    s += (s.empty() ? "" : " ") + a + " " + b + " " + a + "^-1 " + b + "^-1";
  }
  return s;
}

std::string canonical_basis_status_message(CanonicalBasisStatus status) {
  switch (status) {
    case CanonicalBasisStatus::Ok: return "ok";
    case CanonicalBasisStatus::NotClosed: return "the surface has boundary; take its double cover first";
    case CanonicalBasisStatus::GenusZero: return "the surface is a sphere: its fundamental group is trivial";
    case CanonicalBasisStatus::InvalidBaseVertex: return "the base vertex is out of range";
    case CanonicalBasisStatus::NotConnected: return "the surface is not connected";
    case CanonicalBasisStatus::Failed: return "the canonical basis could not be built";
  }
  return "unknown status";
}

Outcome CanonicalBasis::outcome() const {
  if (status == CanonicalBasisStatus::Ok) return Outcome::success();
  return Outcome::failure(status == CanonicalBasisStatus::Failed ? Status::Failed : Status::InvalidInput,
                          "canonical basis: " + canonical_basis_status_message(status) + (reason.empty() ? "" : ": " + reason));
}

namespace {

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Point = Eigen::Vector2d;
double cross2(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// The halfedge path of a Dijkstra search through free vertices: back along `parent` from the
// free vertex `end` to the blocked start, then the final halfedge `last` into the blocked end.
std::vector<Index> path_from_parents(const HalfedgeMesh& m, const std::vector<Index>& parent, const std::vector<char>& blocked,
                                     Index end, Index last) {
  std::vector<Index> path{last};
  for (Index v = end;;) {
    const Index h = parent[v];
    path.push_back(h);
    if (blocked[m.tail(h)]) break;
    v = m.tail(h);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// The input mesh under edge splits, with the maps back to the input and the wall/blocked flags
// of the current loop system: loop edges are walls, loop vertices (and the base) are blocked.
class Refiner {
 public:
  Refiner(const HalfedgeMesh& input, const EdgeData<double>& lengths) : input_(input) {
    r.mesh = input;
    r.lengths = lengths;
    r.input_face.resize(input.face_count());
    std::iota(r.input_face.begin(), r.input_face.end(), 0);
    r.input_point.resize(input.vertex_count());
    for (Index v = 0; v < input.vertex_count(); ++v) {
      SurfacePoint& p = r.input_point[v];
      p.input_vertex = v;
      p.face = input.face(input.vertex_halfedge(v));
      const Triangle t = input.face_vertices(p.face);
      for (int k = 0; k < 3; ++k) p.bary[k] = t[k] == v ? 1.0 : 0.0;
    }
    wall.assign(input.edge_count(), 0);
    blocked.assign(input.vertex_count(), 0);
  }

  // Splits edge e at parameter s from tail(2e) in the flat metric of its triangles (Stewart's
  // theorem for the new edges); returns the new vertex. Edge e keeps its tail part,
  // edge_count() before the call becomes the other part. Corner positions, when tracked, are
  // interpolated: the split does not move anything in the plane.
  Index split(Index e, double s = 0.5) {
    const HalfedgeMesh& m = r.mesh;
    const Index h = 2 * e, t = 2 * e + 1;
    const Index hn = m.next(h), hp = m.prev(h), tn = m.next(t), tp = m.prev(t);
    const Index a = m.tail(h), b = m.head(h);
    auto len = [&](Index g) { return r.lengths[HalfedgeMesh::edge(g)]; };
    const double l = r.lengths[e];
    auto stewart = [l, s](double to_a, double to_b) {
      return std::sqrt(std::max(0.0, (1 - s) * to_a * to_a + s * to_b * to_b - s * (1 - s) * l * l));
    };
    const double to_c = stewart(len(hp), len(hn));
    const double to_d = stewart(len(tn), len(tp));
    const Index f1 = r.input_face[m.face(h)], f2 = r.input_face[m.face(t)];
    const Index e0 = m.edge_count();
    const std::array<double, 3> ba = bary_in(r.input_point[a], f1), bb = bary_in(r.input_point[b], f1);

    const Index v = r.mesh.split_edge(e);
    r.lengths.values.resize(r.mesh.edge_count());
    r.lengths[e] = s * l;
    r.lengths[e0] = (1 - s) * l;
    r.lengths[e0 + 1] = to_c;
    r.lengths[e0 + 2] = to_d;
    r.input_face.push_back(f1);
    r.input_face.push_back(f2);
    wall.resize(r.mesh.edge_count(), 0);
    wall[e0] = wall[e];
    blocked.push_back(0);
    if (!corner.empty()) {
      // split_edge's faces: (a, v, c) = h n1 hp, (v, b, c) = h1 hn n1t, (v, a, d) = t tn n2,
      // (b, v, d) = t1 n2t tp, with h1 = 2 e0, n1 = 2 (e0 + 1), n2 = 2 (e0 + 2) + 0 (d -> v).
      const Point pa = corner[h], pb = corner[hn], pc = corner[hp], pd = corner[tp];
      const Point pv = (1 - s) * pa + s * pb;
      corner.resize(r.mesh.halfedge_count());
      const Index h1 = 2 * e0, t1 = h1 + 1, n1 = 2 * (e0 + 1), n1t = n1 + 1, n2 = 2 * (e0 + 2), n2t = n2 + 1;
      corner[h] = pa, corner[n1] = pv, corner[hp] = pc;
      corner[h1] = pv, corner[hn] = pb, corner[n1t] = pc;
      corner[t] = pv, corner[tn] = pa, corner[n2] = pd;
      corner[t1] = pb, corner[n2t] = pv, corner[tp] = pd;
    }

    SurfacePoint p;
    p.face = f1;
    int zero = -1, zeros = 0;
    for (int k = 0; k < 3; ++k) {
      p.bary[k] = (1 - s) * ba[k] + s * bb[k];
      if (p.bary[k] == 0.0) zero = k, ++zeros;
    }
    if (zeros == 1) {  // on the input edge opposite corner `zero`
      const int k1 = (zero + 1) % 3, k2 = (zero + 2) % 3;
      const Index h0 = input_.face_halfedge(f1);
      p.input_halfedge = k1 == 0 ? h0 : k1 == 1 ? input_.next(h0) : input_.prev(h0);
      p.t = p.bary[k2];
    }
    r.input_point.push_back(p);
    return v;
  }

  // Positions every corner (halfedge h: tail(h) in face(h)) by the Tutte embedding of the disk
  // the walls cut the surface into, so straight segments can be walked and inserted.
  void embed_corners() {
    const CutMesh cm = cut_along_edges(r.mesh, EdgeData<char>(wall));
    const detail::DiskEmbedding embedding = detail::tutte_embedding(
        cm.mesh, 0, [&](Index k) { return r.lengths[HalfedgeMesh::edge(cm.original_halfedge[k])]; });
    if (!embedding.failure.empty()) throw Failure("embedding the cut disk: " + embedding.failure);
    corner.assign(r.mesh.halfedge_count(), Point::Zero());
    for (Index k = 0; k < cm.mesh.halfedge_count(); ++k)
      if (!cm.mesh.is_boundary_halfedge(k)) corner[cm.original_halfedge[k]] = embedding.position[cm.mesh.tail(k)];
  }

  // Inserts the straight segment of the corner embedding from vertex `from` (inside the disk) to
  // the corner `to_corner` (a halfedge leaving the end vertex, on the disk's boundary) by
  // splitting every edge it crosses where it crosses it; returns its halfedges. Segments from
  // one inside point never cross each other, so rays inserted one after another stay disjoint,
  // and each runs straight rather than beside the previous one.
  std::vector<Index> straight_ray(Index from, Index to_corner) {
    const HalfedgeMesh& m = r.mesh;
    const Index to = m.tail(to_corner);
    const Point target = corner[to_corner];
    const Point p0 = corner[outgoing_of(from).front()], dir = target - p0;
    auto side = [&](Index h) { return cross2(dir, corner[h] - p0); };
    // The face around vertex v (on the line) the segment enters: its halfedge leaving v.
    auto fan_face = [&](Index v) {
      Index first = kInvalidIndex;
      double best = -1e300;
      for (Index h : outgoing_of(v)) {
        if (m.is_boundary_halfedge(h)) continue;
        const Point pf = corner[h], d = dir.normalized();
        const double score = std::min(cross2((corner[m.next(h)] - pf).normalized(), d),
                                      cross2(d, (corner[m.prev(h)] - pf).normalized()));
        if (score > best) best = score, first = h;
      }
      return first;
    };
    // Snapping onto a vertex near the segment instead of crossing an edge right beside it avoids
    // slivers. The vertex moves onto the segment (so later rays still cannot cross this one),
    // which is allowed when it is free and its triangles stay positively oriented.
    constexpr double kSnap = 0.2;
    auto try_snap = [&](Index v) {
      if (blocked[v]) return false;
      const Point d = dir.normalized();
      const Point moved = p0 + (corner[outgoing_of(v).front()] - p0).dot(d) * d;
      for (Index h : outgoing_of(v)) {
        const Point b = corner[m.next(h)], c = corner[m.prev(h)];
        const double before = cross2(b - corner[h], c - corner[h]), after = cross2(b - moved, c - moved);
        if (!(after > 0.25 * before)) return false;
      }
      for (Index h : outgoing_of(v)) corner[h] = moved;
      return true;
    };
    // Events: a crossing (halfedge on the side the segment comes from, parameter from its tail)
    // or a vertex the segment passes (with the halfedge of the face it leaves the vertex into).
    struct Event {
      Index halfedge;
      double s;  // < 0: a vertex event, halfedge = its fan halfedge
    };
    std::vector<Event> events;
    Index fan = fan_face(from);
    Index g = m.next(fan);
    for (Index guard = 0;; ++guard) {
      if (guard > m.face_count()) throw Failure("a ray did not reach its end");
      // In the face of g: does it hold the end? (Only right after leaving a vertex.)
      if (fan != kInvalidIndex) {
        if (m.head(fan) == to && corner[m.next(fan)] == target) break;
        if (m.tail(m.prev(fan)) == to && corner[m.prev(fan)] == target) break;
      }
      if (wall[HalfedgeMesh::edge(g)]) throw Failure("a ray met a wall before its end");
      const double da = side(g), db = side(m.next(g));
      if (da * db > 0 || da == db) throw Failure("a ray lost its way (degenerate embedding)");
      const double t = da / (da - db);
      const Index near = t < kSnap ? m.tail(g) : t > 1 - kSnap ? m.head(g) : kInvalidIndex;
      const Index previous_edge = events.empty() || events.back().s < 0 ? kInvalidIndex
                                                                         : HalfedgeMesh::edge(events.back().halfedge);
      const bool near_previous = previous_edge != kInvalidIndex &&
                                 (m.tail(2 * previous_edge) == near || m.head(2 * previous_edge) == near);
      if (near != kInvalidIndex && near != to && !near_previous && try_snap(near)) {
        fan = fan_face(near);
        events.push_back({fan, -1});
        g = m.next(fan);
        continue;
      }
      events.push_back({g, t});
      fan = kInvalidIndex;
      // gt runs head(g) -> tail(g) in the next face, n1 from tail(g) to its third vertex, n2 back.
      const Index gt = HalfedgeMesh::twin(g), n1 = m.next(gt), n2 = m.next(n1);
      if (m.tail(n2) == to && corner[n2] == target) break;
      // The line separates tail(g) from head(g); it leaves between the third vertex and the one
      // of those two on the other side of it.
      g = (side(n2) > 0) == (side(gt) > 0) ? n1 : n2;
    }
    // Realize: split at the crossings in order; each new point is joined to the previous one
    // (the vertex opposite the crossed halfedge in its face at that time).
    std::vector<Index> path;
    Index previous = from, far_edge = kInvalidIndex, last_fan = fan_face(from);
    auto halfedge_between = [&](Index u, Index w) {
      Index found = kInvalidIndex;
      for (Index h : outgoing_of(u))
        if (m.head(h) == w) {
          if (found != kInvalidIndex) throw Failure("a ray passes two vertices joined twice");
          found = h;
        }
      if (found == kInvalidIndex) throw Failure("a ray's consecutive points are not joined");
      return found;
    };
    for (const Event& event : events) {
      if (event.s < 0) {
        const Index w = m.tail(event.halfedge);
        path.push_back(far_edge != kInvalidIndex ? (m.tail(2 * far_edge) == previous ? 2 * far_edge : 2 * far_edge + 1)
                                                 : halfedge_between(previous, w));
        previous = w, far_edge = kInvalidIndex, last_fan = event.halfedge;
        continue;
      }
      const Index h = event.halfedge, e = HalfedgeMesh::edge(h);
      const bool even = h == 2 * e;
      const Index e0 = m.edge_count();
      const Index v = split(e, even ? event.s : 1 - event.s);
      const Index back = even ? e0 + 1 : e0 + 2;  // split's new edge to the vertex opposite h
      path.push_back(m.tail(2 * back) == previous ? 2 * back : 2 * back + 1);
      if (m.head(path.back()) != v) throw Failure("a ray's crossing is not joined to its previous point");
      previous = v, far_edge = even ? e0 + 2 : e0 + 1, last_fan = kInvalidIndex;
    }
    (void)last_fan;
    path.push_back(far_edge != kInvalidIndex ? (m.tail(2 * far_edge) == previous ? 2 * far_edge : 2 * far_edge + 1)
                                             : halfedge_between(previous, to));
    if (m.head(path.back()) != to) throw Failure("a ray's last edge is missing");
    return path;
  }
  // Splits every non-wall edge at the given vertices whose both ends are blocked, so the disk
  // left by the walls has no chord and its interior stays connected.
  void split_chords(const std::vector<Index>& vertices) {
    std::vector<Index> edges;
    for (Index v : vertices) {
      if (!blocked[v]) continue;
      const Index start = r.mesh.vertex_halfedge(v);
      Index h = start;
      do {
        if (!wall[HalfedgeMesh::edge(h)] && blocked[r.mesh.head(h)]) edges.push_back(HalfedgeMesh::edge(h));
        h = r.mesh.next_outgoing(h);
      } while (h != start);
    }
    for (Index e : edges) {
      const Index h = 2 * e;
      if (!wall[e] && blocked[r.mesh.tail(h)] && blocked[r.mesh.head(h)]) split(e);
    }
  }

  // A new path across the region left by the walls, from the corner of one of `from_corners` to
  // the corner of `to_corner` (halfedges with a face, leaving the vertex: the corner is the
  // wedge of faces between walls that contains their face), along a Tutte chord of that region.
  std::vector<Index> chord(const std::vector<Index>& from_corners, Index to_corner) const {
    const CutMesh cm = cut_along_edges(r.mesh, EdgeData<char>(wall));
    std::vector<Index> cut_of(r.mesh.halfedge_count(), kInvalidIndex);
    for (Index k = 0; k < cm.mesh.halfedge_count(); ++k)
      if (!cm.mesh.is_boundary_halfedge(k)) cut_of[cm.original_halfedge[k]] = k;
    std::vector<Index> from;
    for (Index h : from_corners) from.push_back(cm.mesh.tail(cut_of[h]));
    const detail::ChordPath path =
        detail::tutte_chord_path(cm.mesh, from, cm.mesh.tail(cut_of[to_corner]),
                                 [&](Index k) { return r.lengths[HalfedgeMesh::edge(cm.original_halfedge[k])]; });
    if (path.halfedges.empty()) throw Failure("routing a loop: " + path.failure);
    std::vector<Index> out;
    for (Index k : path.halfedges) out.push_back(cm.original_halfedge[k]);
    return out;
  }

  // The cheapest path through free vertices from one of the `sources` halfedges (leaving a
  // blocked start) to one of the `targets` halfedges (entering a blocked end), each step h
  // costing cost(h) > 0. Bounded: it stops once no cheaper end can be found, and touches only the
  // vertices it reaches (the arrays in `search_` are reset through their touched list, never
  // cleared whole), so a route across a small region costs that region. When a free vertex has
  // several target halfedges the cheapest one is its end. Empty when no free path joins them.
  template <class Cost>
  std::vector<Index> cheapest_path(const Cost& cost, const std::vector<Index>& sources, const std::vector<Index>& targets) {
    const HalfedgeMesh& m = r.mesh;
    const double inf = std::numeric_limits<double>::infinity();
    SearchArrays& a = search_;
    a.fit(m.vertex_count());
    std::unordered_map<Index, Index> target_of;  // free vertex -> its cheapest final halfedge
    for (Index g : targets) {
      const Index w = m.tail(g);
      if (blocked[w]) continue;
      auto [it, fresh] = target_of.emplace(w, g);
      if (!fresh && cost(g) < cost(it->second)) it->second = g;
    }
    auto relax = [&](Index w, double d, Index h) {
      if (d >= a.dist[w]) return;
      if (a.dist[w] == inf) a.touched.push_back(w);
      a.dist[w] = d, a.parent[w] = h, a.push(d, w);
    };
    for (Index s : sources)
      if (!blocked[m.head(s)]) relax(m.head(s), cost(s), s);
    double best = inf;
    Index best_vertex = kInvalidIndex;
    while (!a.heap.empty()) {
      const auto [d, v] = a.pop();
      if (d > a.dist[v]) continue;
      if (d >= best) break;
      if (const auto it = target_of.find(v); it != target_of.end() && d + cost(it->second) < best)
        best = d + cost(it->second), best_vertex = v;
      const Index start = m.vertex_halfedge(v);
      Index h = start;
      do {
        if (!blocked[m.head(h)]) relax(m.head(h), d + cost(h), h);
        h = m.next_outgoing(h);
      } while (h != start);
    }
    std::vector<Index> path;
    if (best_vertex != kInvalidIndex) path = path_from_parents(m, a.parent, blocked, best_vertex, target_of.at(best_vertex));
    a.reset();
    return path;
  }

  // Shortest path through free vertices from one of the `sources` to one of the `targets` (as in
  // cheapest_path), kept a few rings away from the walls wherever there is room. A pure shortest
  // path hugs the walls, and a loop routed right beside another forces chord splits between
  // them; weighting each step by 1 + kRepulsion / hops^2, hops the ring distance to the walls
  // capped at kHopCap, keeps it a few rings away. The hop field is computed on the first call
  // and then kept up to date by raise() and lower() around the loops they change (a pass over
  // the whole mesh per call cost 0.2 s at genus 146, 2.6M vertices, for ~900 calls), until
  // forget_hops().
  // With `band_width` > 0 the search keeps to the free vertices within that many rings of
  // `band_around` (see mark_band).
  std::vector<Index> route(const std::vector<Index>& sources, const std::vector<Index>& targets,
                           const std::vector<Index>& band_around = {}, int band_width = 0) {
    const HalfedgeMesh& m = r.mesh;
    constexpr double kRepulsion = 8.0;
    if (hops_.empty()) {
      hops_.assign(m.vertex_count(), kHopCap);
      std::vector<Index> all;
      for (Index v = 0; v < m.vertex_count(); ++v) all.push_back(v);
      settle_hops(all, true);
    }
    const std::vector<Index> band = band_width > 0 ? mark_band(band_around, band_width) : std::vector<Index>{};
    auto cost = [&](Index h) -> double {
      const Index w = m.head(h);
      if (band_width > 0 && !blocked[w] && !band_[w]) return std::numeric_limits<double>::infinity();
      const double k = hops_[w] == 0 ? hops_[m.tail(h)] : hops_[w];
      return r.lengths[HalfedgeMesh::edge(h)] * (1.0 + kRepulsion / (k * k));
    };
    std::vector<Index> path = cheapest_path(cost, sources, targets);
    for (Index v : band) band_[v] = 0;
    return path;
  }

  // Sets band_ on the free vertices within `width` rings of the free ones among `from`, through
  // free vertices, and returns them (the caller clears band_ on them).
  std::vector<Index> mark_band(const std::vector<Index>& from, int width) {
    const HalfedgeMesh& m = r.mesh;
    band_.resize(m.vertex_count(), 0);
    std::vector<Index> band, ring, next;
    for (Index w : from)
      if (!blocked[w] && !band_[w]) band_[w] = 1, band.push_back(w), ring.push_back(w);
    for (int level = 1; level < width && !ring.empty(); ++level) {
      next.clear();
      for (Index v : ring) for_each_outgoing(v, [&](Index h) {
          const Index w = m.head(h);
          if (!blocked[w] && !band_[w]) band_[w] = 1, band.push_back(w), next.push_back(w);
        });
      std::swap(ring, next);
    }
    return band;
  }
  void forget_hops() { hops_.clear(); }

  template <class Visit>
  void for_each_outgoing(Index v, const Visit& visit) const {
    const Index start = r.mesh.vertex_halfedge(v);
    Index h = start;
    do visit(h), h = r.mesh.next_outgoing(h);
    while (h != start);
  }

  // Makes the path a wall and blocks its vertices, then removes the chords this creates.
  void raise(const std::vector<Index>& path) {
    std::vector<Index> vertices, changed;
    for (Index h : path) {
      wall[HalfedgeMesh::edge(h)] = 1;
      vertices.push_back(r.mesh.head(h));
      if (!blocked[r.mesh.head(h)]) changed.push_back(r.mesh.head(h));
      blocked[r.mesh.head(h)] = 1;
    }
    vertices.push_back(r.mesh.tail(path.front()));
    const Index before = r.mesh.vertex_count();
    split_chords(vertices);
    if (!hops_.empty()) {  // the newly blocked vertices and the chords' midpoints
      for (Index v = before; v < r.mesh.vertex_count(); ++v) changed.push_back(v);
      update_hops(changed);
    }
  }

  void lower(const std::vector<Index>& path) {
    for (Index h : path) wall[HalfedgeMesh::edge(h)] = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) blocked[r.mesh.head(path[k])] = 0;
    if (!hops_.empty()) {
      std::vector<Index> vertices;
      for (std::size_t k = 0; k + 1 < path.size(); ++k) vertices.push_back(r.mesh.head(path[k]));
      update_hops(vertices);
    }
  }


  std::vector<Index> outgoing_of(Index v) const {
    std::vector<Index> out;
    const Index start = r.mesh.vertex_halfedge(v);
    Index h = start;
    do out.push_back(h), h = r.mesh.next_outgoing(h);
    while (h != start);
    return out;
  }

  RefinedMesh r;
  std::vector<char> wall;
  std::vector<char> blocked;
  std::vector<Point> corner;  // per halfedge when tracked: its tail's position in the disk

  // Per-vertex arrays of a Dijkstra search, kept between searches: every entry is at its rest
  // value (infinity, kInvalidIndex) except those in `touched`, which reset() restores. A search
  // then costs the vertices it reaches, not the mesh (at genus 146 there are hundreds of them).
  struct SearchArrays {
    std::vector<double> dist;
    std::vector<Index> parent;
    std::vector<Index> touched;
    std::vector<std::pair<double, Index>> heap;  // a min-heap under std::greater
    void push(double d, Index v) {
      heap.push_back({d, v});
      std::push_heap(heap.begin(), heap.end(), std::greater<>());
    }
    std::pair<double, Index> pop() {
      std::pop_heap(heap.begin(), heap.end(), std::greater<>());
      const auto top = heap.back();
      heap.pop_back();
      return top;
    }
    void fit(Index n) {
      if (Index(dist.size()) < n) dist.resize(n, std::numeric_limits<double>::infinity()), parent.resize(n, kInvalidIndex);
    }
    void reset() {
      for (Index v : touched) dist[v] = std::numeric_limits<double>::infinity(), parent[v] = kInvalidIndex;
      touched.clear();
      heap.clear();
    }
  };
  SearchArrays search_, label_;  // label_: frontier_path's nearer-arc search
  std::vector<char> arc_;        // per vertex, 0 outside label_.touched: the nearer arc
  std::vector<char> frontier_;   // per vertex, 0 outside label_.touched: 1 on the frontier, 2 off it
  std::vector<char> band_;       // per vertex, 0 outside the band of mark_band
  std::vector<char> near_seed_;  // per halfedge, 0 outside banded_frontier_path's near seeds

 private:
  static constexpr std::uint8_t kHopCap = 8;
  std::vector<std::uint8_t> hops_;  // per vertex: ring distance to a blocked vertex, capped; empty: not kept

  // Recomputes the hop field on every vertex within kHopCap - 1 rings of `changed` (the vertices
  // whose blocked flag changed, and new ones) through free or changed vertices. Other vertices
  // keep their value: a nearest blocked vertex is reached through free vertices only, so a
  // change elsewhere can neither lower their capped distance nor have been their nearest wall.
  // (Not walking through the base matters: at genus 146 it has thousands of edges.)
  void update_hops(const std::vector<Index>& changed) {
    const HalfedgeMesh& m = r.mesh;
    hops_.resize(m.vertex_count(), kHopCap);
    in_region_.resize(m.vertex_count(), 0);
    std::vector<Index> region, ring, next;
    for (Index v : changed)
      if (!in_region_[v]) in_region_[v] = 1, region.push_back(v), ring.push_back(v);
    for (int level = 1; level < kHopCap && !ring.empty(); ++level) {
      next.clear();
      for (Index v : ring) {
        if (level > 1 && blocked[v]) continue;
        for_each_outgoing(v, [&](Index h) {
          const Index w = m.head(h);
          if (!in_region_[w] && !blocked[w]) in_region_[w] = 1, region.push_back(w), next.push_back(w);
        });
      }
      std::swap(ring, next);
    }
    settle_hops(region, false);
    for (Index v : region) in_region_[v] = 0;
  }

  // The hop field on `region` (in_region_ set on it, or the whole mesh) from its blocked
  // vertices and the values just outside it, by a bucketed breadth-first search.
  void settle_hops(const std::vector<Index>& region, bool whole) {
    const HalfedgeMesh& m = r.mesh;
    std::array<std::vector<Index>, kHopCap> bucket;
    for (Index v : region) hops_[v] = blocked[v] ? 0 : kHopCap;
    for (Index v : region) {
      if (!whole && !blocked[v])
        for_each_outgoing(v, [&](Index h) {
          const Index w = m.head(h);
          if (!in_region_[w]) hops_[v] = std::min<std::uint8_t>(hops_[v], std::uint8_t(std::min<int>(kHopCap, hops_[w] + 1)));
        });
      if (hops_[v] < kHopCap) bucket[hops_[v]].push_back(v);
    }
    for (int level = 0; level + 1 < kHopCap; ++level)
      for (std::size_t k = 0; k < bucket[level].size(); ++k) {
        const Index v = bucket[level][k];
        if (hops_[v] != level) continue;
        for_each_outgoing(v, [&](Index h) {
          const Index w = m.head(h);
          if ((whole || in_region_[w]) && hops_[w] > level + 1) {
            hops_[w] = std::uint8_t(level + 1);
            bucket[level + 1].push_back(w);
          }
        });
      }
  }

  std::vector<char> in_region_;  // per vertex, 0 outside update_hops' region

  std::array<double, 3> bary_in(const SurfacePoint& p, Index f) const {
    if (p.face == f) return p.bary;
    const Triangle t = input_.face_vertices(f);
    std::array<double, 3> out{0, 0, 0};
    auto corner = [&](Index v) {
      for (int k = 0; k < 3; ++k)
        if (t[k] == v) return k;
      throw Failure("refinement: vertex " + std::to_string(v) + " is not a corner of input face " + std::to_string(f));
    };
    if (p.input_vertex != kInvalidIndex) {
      out[corner(p.input_vertex)] = 1;
      return out;
    }
    if (p.input_halfedge != kInvalidIndex) {
      const Index h = p.input_halfedge;
      if (input_.face(h) != f && input_.face(HalfedgeMesh::twin(h)) != f)
        throw Failure("refinement: a split point is not on input face " + std::to_string(f));
      out[corner(input_.tail(h))] = 1 - p.t;
      out[corner(input_.head(h))] = p.t;
      return out;
    }
    throw Failure("refinement: a split point inside one input face is used from another");
  }

  const HalfedgeMesh& input_;
};

// The polygonal schema of a one-vertex system of loops, read from the cyclic order of the loop
// ends around the base. Letter +(i+1) is loop i forwards, -(i+1) backwards.
struct Schema {
  std::vector<int> word;
  std::vector<Index> out_dart;  // per side: the halfedge it leaves the base by
  std::unordered_map<Index, int> dart;
};

Schema trace_schema(const HalfedgeMesh& m, const std::vector<std::vector<Index>>& loops) {
  Schema s;
  for (int i = 0; i < int(loops.size()); ++i) {
    s.dart[loops[i].front()] = i + 1;
    s.dart[HalfedgeMesh::twin(loops[i].back())] = -(i + 1);
  }
  const Index start = loops[0].front();
  Index out = start;
  do {
    const int letter = s.dart.at(out);
    s.word.push_back(letter);
    s.out_dart.push_back(out);
    const auto& loop = loops[std::abs(letter) - 1];
    const Index arrive = letter > 0 ? HalfedgeMesh::twin(loop.back()) : loop.front();
    // Keep the disk on the left: leave by the next loop end clockwise from the arrival.
    out = m.prev_outgoing(arrive);
    while (!s.dart.count(out)) out = m.prev_outgoing(out);
  } while (out != start && s.word.size() <= 4 * loops.size());
  return s;
}

// A path through the middle of a region of the disk the walls leave, found without a linear
// solve. The region's boundary is split into two arcs, given by `seeds`: halfedges from a
// boundary vertex into the region with the arc (1 or 2) of their tail. One multi-source
// Dijkstra labels every free vertex by the arc nearer to it, and the path is a shortest path
// through free vertices, from one of the `sources` (halfedges leaving the start) to one of the
// `targets` (halfedges entering the end), in which a step onto a vertex off the frontier between
// the two labels costs kOffFrontier times its length. The frontier joins the two points where
// the arcs meet as far from both arcs as the region allows, which keeps successive loops apart
// as a Tutte chord does, for two Dijkstra runs instead of a cut and a sparse factorization of
// the whole disk (at 1M faces 0.3 s against 3-5 s, measured on the shared machine). Empty when
// no free path joins the ends.
std::vector<Index> frontier_path(Refiner& R, const std::vector<std::pair<Index, char>>& seeds,
                                 const std::vector<Index>& sources, const std::vector<Index>& targets) {
  const HalfedgeMesh& m = R.r.mesh;
  const std::vector<char>& blocked = R.blocked;
  const double inf = std::numeric_limits<double>::infinity();
  auto length = [&](Index h) -> double { return R.r.lengths[HalfedgeMesh::edge(h)]; };
  Refiner::SearchArrays& a = R.label_;
  a.fit(m.vertex_count());
  R.arc_.resize(m.vertex_count(), 0);
  R.frontier_.resize(m.vertex_count(), 0);

  // 1. The nearer arc of every free vertex of the region. The search stops once one arc has no
  // vertex left to settle: its part is then complete, every vertex not reached belongs to the
  // other arc (`rest`), and so the frontier is known exactly without labelling the whole region
  // (a diagonal's short arc has a small part; the rest of the disk is never visited).
  std::array<Index, 3> unsettled{0, 0, 0};  // per arc: reached vertices still in the queue
  auto relax = [&](Index w, double d, char label) {
    if (d >= a.dist[w]) return;
    if (a.dist[w] == inf) a.touched.push_back(w);
    else --unsettled[R.arc_[w]];
    ++unsettled[label];
    a.dist[w] = d, R.arc_[w] = label, a.push(d, w);
  };
  for (const auto& [h, label] : seeds)
    if (!blocked[m.head(h)]) relax(m.head(h), length(h), label);
  while (!a.heap.empty() && unsettled[1] > 0 && unsettled[2] > 0) {
    const auto [d, v] = a.pop();
    if (d > a.dist[v]) continue;
    --unsettled[R.arc_[v]];
    const Index start = m.vertex_halfedge(v);
    Index h = start;
    do {
      if (!blocked[m.head(h)]) relax(m.head(h), d + length(h), R.arc_[v]);
      h = m.next_outgoing(h);
    } while (h != start);
  }
  const char rest = unsettled[1] > 0 ? 1 : 2;
  auto arc = [&](Index v) -> char { return blocked[v] ? 0 : R.arc_[v] != 0 ? R.arc_[v] : rest; };

  // 2. The path that keeps to the frontier.
  constexpr double kOffFrontier = 4.0;
  std::vector<Index> asked;  // vertices whose frontier_ entry is set
  auto on_frontier = [&](Index w) -> bool {
    if (R.frontier_[w] == 0) {
      bool found = false;
      const Index start = m.vertex_halfedge(w);
      Index h = start;
      do {
        const char label = arc(m.head(h));
        found = found || (label != 0 && label != arc(w));
        h = m.next_outgoing(h);
      } while (h != start);
      R.frontier_[w] = found ? 1 : 2;
      asked.push_back(w);
    }
    return R.frontier_[w] == 1;
  };
  auto cost = [&](Index h) -> double {
    const Index w = m.head(h);
    return length(h) * (blocked[w] || on_frontier(w) ? 1.0 : kOffFrontier);
  };
  std::vector<Index> path = R.cheapest_path(cost, sources, targets);
  for (Index v : asked) R.frontier_[v] = 0;
  for (Index v : a.touched) R.arc_[v] = 0;
  a.reset();
  return path;
}

// The halfedges leaving tail(first) strictly between wall halfedge `first` and the next wall
// counter-clockwise: the wedge of faces on the left of `first`.
std::vector<Index> wedge_after(const Refiner& R, Index first) {
  std::vector<Index> wedge;
  for (Index h = R.r.mesh.next_outgoing(first); !R.wall[HalfedgeMesh::edge(h)] && h != first;
       h = R.r.mesh.next_outgoing(h))
    wedge.push_back(h);
  return wedge;
}

// The diagonal's path through a band of the disk along its near arc only. The disk a high-genus
// system leaves is thin (at genus 146 most of its vertices are within two rings of a side), so a
// labelling from both arcs at once, even one that stops when the near arc's part is complete,
// reaches most of the disk: the far arc is most of the boundary. Here the region is the band of
// free vertices within `width` rings of the near arc (`near_seeds`, halfedges from its vertices
// into the disk), the far arc is whatever other side borders the band (a blocked neighbour other
// than the base, reached by a halfedge that is not a near seed), and vertices outside the band
// count as the far arc's: where the true frontier lies beyond the band, the band's edge stands
// in for it. Labelling, frontier and search then cost the band, O(width * near arc). Empty when
// the band holds no path between the corners.
std::vector<Index> banded_frontier_path(Refiner& R, Index base, const std::vector<Index>& near_seeds,
                                        const std::vector<Index>& sources, const std::vector<Index>& targets,
                                        int width) {
  const HalfedgeMesh& m = R.r.mesh;
  const std::vector<char>& blocked = R.blocked;
  auto length = [&](Index h) -> double { return R.r.lengths[HalfedgeMesh::edge(h)]; };
  R.near_seed_.resize(m.halfedge_count(), 0);
  R.arc_.resize(m.vertex_count(), 0);
  R.frontier_.resize(m.vertex_count(), 0);

  // 1. The band.
  std::vector<Index> near_vertices;
  for (Index h : near_seeds) R.near_seed_[h] = 1, near_vertices.push_back(m.head(h));
  const std::vector<Index> band = R.mark_band(near_vertices, width);

  // 2. The nearer arc of every band vertex, by one Dijkstra inside the band.
  Refiner::SearchArrays& a = R.label_;
  a.fit(m.vertex_count());
  auto relax = [&](Index w, double d, char label) {
    if (d >= a.dist[w]) return;
    if (a.dist[w] == std::numeric_limits<double>::infinity()) a.touched.push_back(w);
    a.dist[w] = d, R.arc_[w] = label, a.push(d, w);
  };
  for (Index h : near_seeds)
    if (!blocked[m.head(h)]) relax(m.head(h), length(h), 1);
  for (Index v : band)
    R.for_each_outgoing(v, [&](Index h) {
      const Index w = m.head(h), in = HalfedgeMesh::twin(h);
      if (blocked[w] && w != base && !R.near_seed_[in]) relax(v, length(in), 2);
    });
  while (!a.heap.empty()) {
    const auto [d, v] = a.pop();
    if (d > a.dist[v]) continue;
    R.for_each_outgoing(v, [&](Index h) {
      const Index w = m.head(h);
      if (R.band_[w]) relax(w, d + length(h), R.arc_[v]);
    });
  }
  auto arc = [&](Index v) -> char { return blocked[v] ? 0 : R.band_[v] ? R.arc_[v] : 2; };

  // 3. The path that keeps to the frontier, inside the band.
  constexpr double kOffFrontier = 4.0;
  std::vector<Index> asked;
  auto on_frontier = [&](Index w) -> bool {
    if (R.frontier_[w] == 0) {
      bool found = false;
      R.for_each_outgoing(w, [&](Index h) {
        const char label = arc(m.head(h));
        found = found || (label != 0 && label != arc(w));
      });
      R.frontier_[w] = found ? 1 : 2;
      asked.push_back(w);
    }
    return R.frontier_[w] == 1;
  };
  auto cost = [&](Index h) -> double {
    const Index w = m.head(h);
    if (blocked[w]) return length(h);
    if (!R.band_[w]) return std::numeric_limits<double>::infinity();
    return length(h) * (on_frontier(w) ? 1.0 : kOffFrontier);
  };
  std::vector<Index> path = R.cheapest_path(cost, sources, targets);
  for (Index v : asked) R.frontier_[v] = 0;
  for (Index v : a.touched) R.arc_[v] = 0;
  a.reset();
  for (Index v : band) R.band_[v] = 0;
  for (Index h : near_seeds) R.near_seed_[h] = 0;
  return path;
}

// A diagonal of the disk the loops leave, from corner i to corner j of schema `s`: the frontier
// path between arc 1, the sides from corner i to corner j, and arc 2, the others. Tried first in
// a band along arc 1 (banded_frontier_path), then over the whole disk.
std::vector<Index> medial_diagonal(Refiner& R, Index base, const std::vector<std::vector<Index>>& loops,
                                   const Schema& s, int i, int j) {
  const HalfedgeMesh& m = R.r.mesh;
  const int n = int(s.word.size());
  const int span = ((j - i) % n + n) % n;
  // The halfedges into the disk from the inner vertices of side k.
  auto side_seeds = [&](int k, const auto& emit) {
    const int letter = s.word[k];
    const std::vector<Index>& loop = loops[std::abs(letter) - 1];
    const std::size_t len = loop.size();
    auto step = [&](std::size_t a) -> Index { return letter > 0 ? loop[a] : HalfedgeMesh::twin(loop[len - 1 - a]); };
    for (std::size_t a = 0; a + 1 < len; ++a) {
      const Index in = step(a), out = step(a + 1);
      // The disk is on the left of the side: counter-clockwise from `out` back to `in`.
      for (Index h = m.next_outgoing(out); h != HalfedgeMesh::twin(in); h = m.next_outgoing(h)) emit(h);
    }
  };
  std::vector<Index> targets;
  for (Index h : wedge_after(R, s.out_dart[j])) targets.push_back(HalfedgeMesh::twin(h));
  const std::vector<Index> sources = wedge_after(R, s.out_dart[i]);

  constexpr int kBandWidth = 16;
  // Either arc serves as the near one (the frontier is the same seen from both); the shorter
  // gives the smaller band.
  std::size_t inside = 0, total = 0;
  for (int k = 0; k < n; ++k) {
    const std::size_t len = loops[std::abs(s.word[k]) - 1].size();
    total += len;
    if (((k - i) % n + n) % n < span) inside += len;
  }
  const bool near_inside = 2 * inside <= total;
  std::vector<Index> near_seeds;
  for (int k = near_inside ? 0 : span; k < (near_inside ? span : n); ++k)
    side_seeds((i + k) % n, [&](Index h) { near_seeds.push_back(h); });
  if (std::vector<Index> path = banded_frontier_path(R, base, near_seeds, sources, targets, kBandWidth); !path.empty())
    return path;

  std::vector<std::pair<Index, char>> seeds;
  for (int k = 0; k < n; ++k) {
    const char label = ((k - i) % n + n) % n < span ? 1 : 2;
    side_seeds(k, [&](Index h) { seeds.push_back({h, label}); });
  }
  return frontier_path(R, seeds, sources, targets);
}

// Disjoint rays from the base, inside the disk the walls leave, to `count` corners in the order
// of the disk's boundary (corner(k): a halfedge leaving a boundary vertex, the corner being the
// wedge of faces between walls that holds its face; asked afresh after each ray since raising
// splits edges), each raised as a wall when found. The first is a shortest path. Every later one bisects a
// region between two rays: it runs along the frontier path from the base to the corner in the
// middle of the region's pending corners, arc 1 being the boundary before that corner, arc 2
// the boundary after it. Bisecting keeps the two arcs of every region comparable, so the rays
// spread out from the base as the straight rays of a Tutte embedding do, without its solve.
std::vector<std::vector<Index>> medial_rays(Refiner& R, Index base, int count, const std::function<Index(int)>& corner) {
  const HalfedgeMesh& m = R.r.mesh;
  auto wall = [&](Index h) { return R.wall[HalfedgeMesh::edge(h)] != 0; };
  std::vector<std::vector<Index>> rays(count);
  {
    std::vector<Index> sources, targets;
    for (Index h = m.vertex_halfedge(base), start = h;;) {
      sources.push_back(h);
      if ((h = m.next_outgoing(h)) == start) break;
    }
    Index h = corner(0);
    while (!wall(h))
      if ((h = m.prev_outgoing(h)) == corner(0)) throw Failure("a ray's end is not on a wall");
    for (Index g : wedge_after(R, h)) targets.push_back(HalfedgeMesh::twin(g));
    rays[0] = R.route(sources, targets);
    R.forget_hops();  // the later rays are frontier paths
    if (rays[0].empty()) throw Failure("the first ray found no path");
    R.raise(rays[0]);
  }
  struct Region {
    Index first;               // the ray halfedge leaving the base with the region on its left
    std::vector<int> pending;  // corners still to reach inside it
  };
  std::vector<Region> stack{{rays[0].front(), {}}};
  for (int k = 1; k < count; ++k) stack.front().pending.push_back(k);
  while (!stack.empty()) {
    Region region = std::move(stack.back());
    stack.pop_back();
    if (region.pending.empty()) continue;
    std::unordered_map<Index, std::vector<std::pair<int, Index>>> at_vertex;  // (corner, its halfedge)
    for (int k : region.pending) at_vertex[m.tail(corner(k))].push_back({k, corner(k)});
    // Walk the region's boundary with the region on the left: at each vertex leave by the first
    // wall clockwise from where we came.
    struct Pass {
      Index in, out;
    };
    std::vector<Pass> passes;
    std::vector<std::pair<std::size_t, int>> hits;  // (pass, corner) in walk order
    Index in = region.first;
    while (m.head(in) != base) {
      if (passes.size() > std::size_t(m.halfedge_count())) throw Failure("a ray region's boundary does not close");
      Index out = m.prev_outgoing(HalfedgeMesh::twin(in));
      while (!wall(out)) out = m.prev_outgoing(out);
      if (const auto it = at_vertex.find(m.head(in)); it != at_vertex.end())
        for (const auto& [k, c] : it->second)
          for (Index g = out; g != HalfedgeMesh::twin(in); g = m.next_outgoing(g))
            if (g == c) hits.push_back({passes.size(), k});
      passes.push_back({in, out});
      in = out;
    }
    if (hits.size() != region.pending.size()) throw Failure("a ray region does not hold its corners");
    const auto [mid, middle] = hits[hits.size() / 2];
    std::vector<std::pair<Index, char>> seeds;
    for (std::size_t p = 0; p < passes.size(); ++p) {
      if (p == mid) continue;
      for (Index g = m.next_outgoing(passes[p].out); g != HalfedgeMesh::twin(passes[p].in); g = m.next_outgoing(g))
        seeds.push_back({g, p < mid ? char(1) : char(2)});
    }
    std::vector<Index> targets;
    for (Index g = m.next_outgoing(passes[mid].out); g != HalfedgeMesh::twin(passes[mid].in); g = m.next_outgoing(g))
      targets.push_back(HalfedgeMesh::twin(g));
    std::vector<Index> path = frontier_path(R, seeds, wedge_after(R, region.first), targets);
    if (path.empty()) throw Failure("a ray found no path through its region");
    R.raise(path);
    Region before{region.first, {}}, after{path.front(), {}};
    for (const auto& [p, k] : hits)
      if (p < mid) before.pending.push_back(k);
      else if (p > mid) after.pending.push_back(k);
    rays[middle] = std::move(path);
    stack.push_back(std::move(before));
    stack.push_back(std::move(after));
  }
  return rays;
}

int position(const std::vector<int>& word, int letter) {
  const auto it = std::find(word.begin(), word.end(), letter);
  if (it == word.end()) throw Failure("schema: letter missing");
  return int(it - word.begin());
}

std::vector<int> rotated(const std::vector<int>& word, int r) {
  std::vector<int> out(word.size());
  for (std::size_t k = 0; k < word.size(); ++k) out[k] = word[(k + r) % word.size()];
  return out;
}

bool cyclically_equal(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (rotated(a, int(r)) == b) return true;
  return a.empty();
}

std::string word_text(const std::vector<int>& w) {
  std::string s;
  for (int x : w) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

void append(std::vector<int>& w, const std::vector<int>& word, int from, int to) {
  for (int k = from; k < to; ++k) w.push_back(word[k]);
}

}  // namespace

CanonicalBasis canonical_basis(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                               const CanonicalBasisOptions& options) {
  CanonicalBasis result;
  auto fail = [&](CanonicalBasisStatus status, const std::string& detail = {}) {
    result.status = status;
    result.reason = canonical_basis_status_message(status) + (detail.empty() ? "" : ": " + detail);
    result.loops.clear();
    result.names.clear();
    return result;
  };
  // The base and its distances; the tree-cotree itself is needed only from the root below.
  if (mesh.boundary_loop_count() > 0) return fail(CanonicalBasisStatus::NotClosed);
  if (options.base_vertex && (*options.base_vertex < 0 || *options.base_vertex >= mesh.vertex_count()))
    return fail(CanonicalBasisStatus::InvalidBaseVertex, std::to_string(*options.base_vertex));
  const Index base = result.base_vertex =
      options.base_vertex ? *options.base_vertex : default_base_vertex(mesh, lengths);
  const std::vector<double> distance = detail::shortest_path_tree(mesh, lengths, base).distance;
  for (double d : distance)
    if (!std::isfinite(d)) return fail(CanonicalBasisStatus::NotConnected);
  const int g = result.genus = (2 - int(mesh.euler_characteristic())) / 2;
  if (g == 0) return fail(CanonicalBasisStatus::GenusZero);

  // The cut graph that seeds the starting system comes from a tree-cotree rooted as far from the
  // base as possible: every ray of the starting system leaves the base, and a cut graph passing
  // next to the base would funnel all of them through one thin lane beside it.
  Index root = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (distance[v] > distance[root]) root = v;
  const HomotopyBasis seed = homotopy_basis(mesh, lengths, {root});
  if (seed.status != HomotopyBasisStatus::Ok || seed.genus != g)
    return fail(CanonicalBasisStatus::Failed, "the seed tree-cotree failed: " + seed.reason);

  try {
    Refiner R(mesh, lengths);
    HalfedgeMesh& m = R.r.mesh;
    auto outgoing = [&](Index v) {
      std::vector<Index> out;
      const Index start = m.vertex_halfedge(v);
      Index h = start;
      do out.push_back(h), h = m.next_outgoing(h);
      while (h != start);
      return out;
    };

    // 1. The cut graph: tree and generator edges, pruned of the tree branches that lead nowhere.
    std::vector<Index> degree(m.vertex_count(), 0);
    for (Index e = 0; e < m.edge_count(); ++e) {
      R.wall[e] = seed.tree_edge[e] || !seed.cotree_edge[e];
      if (R.wall[e]) ++degree[m.tail(2 * e)], ++degree[m.head(2 * e)];
    }
    std::vector<Index> leaves;
    for (Index v = 0; v < m.vertex_count(); ++v)
      if (degree[v] == 1) leaves.push_back(v);
    while (!leaves.empty()) {
      const Index v = leaves.back();
      leaves.pop_back();
      if (degree[v] != 1) continue;
      for (Index h : outgoing(v))
        if (R.wall[HalfedgeMesh::edge(h)]) {
          R.wall[HalfedgeMesh::edge(h)] = 0;
          --degree[v];
          if (--degree[m.head(h)] == 1) leaves.push_back(m.head(h));
          break;
        }
    }

    // 2. A target point in the middle of each generator edge; each loop of the starting system
    // will cross the cut graph there once.
    std::vector<Index> target_vertex, target_halfedge;  // target_halfedge: a wall half leaving it
    for (Index e : seed.generator_edges) {
      const Index e0 = m.edge_count();
      target_vertex.push_back(R.split(e));
      target_halfedge.push_back(2 * e0);
    }

    // 3. Push the cut graph off the base: split the edges at the base, then replace the wall
    // edges at the base by the arc of its link that skips the widest gap between them.
    bool base_on_cut = false;
    for (Index h : outgoing(base)) base_on_cut = base_on_cut || R.wall[HalfedgeMesh::edge(h)];
    if (base_on_cut) {
      for (Index h : outgoing(base)) R.split(HalfedgeMesh::edge(h));
      const std::vector<Index> ring = outgoing(base);
      const int n = int(ring.size());
      std::vector<int> walls;
      for (int j = 0; j < n; ++j)
        if (R.wall[HalfedgeMesh::edge(ring[j])]) walls.push_back(j);
      int widest = 0, width = -1;
      for (int s = 0; s < int(walls.size()); ++s) {
        const int next = walls[(s + 1) % walls.size()];
        const int gap = ((next - walls[s]) % n + n) % n + (walls.size() == 1 ? n : 0);
        if (gap > width) width = gap, widest = s;
      }
      const int from = walls[(widest + 1) % walls.size()], to = walls[widest];
      for (int j : walls) R.wall[HalfedgeMesh::edge(ring[j])] = 0;
      for (int j = from; j % n != to; ++j) R.wall[HalfedgeMesh::edge(m.next(ring[j % n]))] = 1;
    }
    for (Index e = 0; e < m.edge_count(); ++e)
      if (R.wall[e]) R.blocked[m.tail(2 * e)] = R.blocked[m.head(2 * e)] = 1;
    if (R.blocked[base]) throw Failure("the cut graph still passes through the base vertex");
    R.blocked[base] = 1;

    // 4. The order of the target sides along the boundary of the disk left by the cut graph.
    std::vector<std::pair<int, int>> order;  // (target, side): side 0 left of target_halfedge
    {
      const CutMesh cm = cut_along_edges(m, EdgeData<char>(R.wall));
      if (cm.mesh.euler_characteristic() != 1 || cm.mesh.boundary_loop_count() != 1)
        throw Failure("the tree-cotree cut graph does not cut the surface into one disk");
      std::unordered_map<Index, std::pair<int, int>> side_of;
      for (int i = 0; i < int(target_halfedge.size()); ++i) {
        side_of[target_halfedge[i]] = {i, 0};
        side_of[HalfedgeMesh::twin(target_halfedge[i])] = {i, 1};
      }
      const Index start = cm.mesh.boundary_loop_halfedge(0);
      Index h = start;
      do {
        const auto it = side_of.find(cm.original_halfedge[HalfedgeMesh::twin(h)]);
        if (it != side_of.end()) order.push_back(it->second);
        h = cm.mesh.prev(h);
      } while (h != start);
      if (order.size() != 2 * target_vertex.size()) throw Failure("a generator edge is missing from the cut boundary");
    }

    // 5. Disjoint rays from the base to both sides of every target, spread out from the base
    // instead of running side by side: bisecting frontier paths (medial_rays), or, should
    // those fail, the straight segments of one Tutte embedding of the disk.
    std::vector<Index> all_blocked;
    for (Index v = 0; v < m.vertex_count(); ++v)
      if (R.blocked[v]) all_blocked.push_back(v);
    R.split_chords(all_blocked);
    // Side 0 is the wedge counter-clockwise from target_halfedge (a wall, never split), side 1
    // the one clockwise.
    auto corner = [&](int k) -> Index {
      const auto [i, side] = order[k];
      return side == 0 ? target_halfedge[i] : m.next(HalfedgeMesh::twin(target_halfedge[i]));
    };
    std::vector<std::array<std::vector<Index>, 2>> rays(target_vertex.size());
    const std::vector<char> wall_before = R.wall, blocked_before = R.blocked;
    bool medial = !options.tutte_routes;
    if (medial) try {
        const std::vector<std::vector<Index>> found = medial_rays(R, base, int(order.size()), corner);
        for (std::size_t k = 0; k < order.size(); ++k) rays[order[k].first][order[k].second] = found[k];
      } catch (const Failure&) {
        medial = false;
      }
    if (!medial) {
      // Raising split no wall edge, so the walls before are those edges; later edges are free.
      R.wall = wall_before, R.blocked = blocked_before;
      R.wall.resize(m.edge_count(), 0), R.blocked.resize(m.vertex_count(), 0);
      R.embed_corners();
      for (std::size_t k = 0; k < order.size(); ++k) {
        std::vector<Index> path = R.straight_ray(base, corner(int(k)));
        R.raise(path);
        rays[order[k].first][order[k].second] = std::move(path);
      }
      R.corner.clear();
    }
    // 6. The starting one-vertex system: ray to the left side, back from the right side.
    std::vector<std::vector<Index>> loops(target_vertex.size());
    for (std::size_t i = 0; i < loops.size(); ++i) {
      loops[i] = rays[i][0];
      for (auto it = rays[i][1].rbegin(); it != rays[i][1].rend(); ++it) loops[i].push_back(HalfedgeMesh::twin(*it));
    }
    std::fill(R.wall.begin(), R.wall.end(), 0);
    std::fill(R.blocked.begin(), R.blocked.end(), 0);
    R.blocked[base] = 1;
    for (const auto& loop : loops) R.raise(loop);

    // 7. Cut and paste until the schema is a product of commutators.
    const int n = 4 * g;
    auto schema = [&]() {
      Schema s = trace_schema(m, loops);
      if (int(s.word.size()) != n)
        throw Failure("the loop system does not cut the surface into one disk (" + std::to_string(s.word.size()) +
                      " sides on the first face, expected " + std::to_string(n) + ")");
      return s;
    };
    // Replaces loop `slot` by a new loop from corner i to corner j (indices into s.out_dart).
    auto paste = [&](const Schema& s, int i, int j, int slot, const std::vector<int>& predicted) {
      const std::vector<Index> old = loops[slot];
      auto replace = [&](std::vector<Index> path) {
        R.lower(loops[slot]);
        R.blocked[base] = 1;
        loops[slot] = std::move(path);
        R.raise(loops[slot]);
        return schema();
      };
      ++result.cut_and_paste_steps;
      if (std::vector<Index> path = options.tutte_routes ? std::vector<Index>{} : medial_diagonal(R, base, loops, s, i, j);
          !path.empty()) {
        Schema after = replace(std::move(path));
        if (cyclically_equal(after.word, predicted)) return after;
        replace(old);  // raising the medial path split no edge of the old loop
      }
      Schema after = replace(R.chord({s.out_dart[i]}, s.out_dart[j]));
      if (!cyclically_equal(after.word, predicted))
        throw Failure("cut and paste gave the schema " + word_text(after.word) + ", expected " + word_text(predicted));
      return after;
    };
    std::set<int> done;  // slots already in a commutator block
    std::vector<std::pair<int, int>> blocks;
    for (Schema s = schema();;) {
      // Every new loop runs beside the sides it replaces, so loops grow and crowd with each
      // step: pick the linked pair x ... y ... x^-1 ... y^-1 that needs the fewest pastes, then
      // the one with the fewest sides under the first diagonal.
      // Positions in the word rotated to `start` come from one table of the letters' places
      // (O(n^2) per step instead of O(n^3): at genus 146, n = 584).
      std::unordered_map<int, int> place;
      for (int k = 0; k < n; ++k) place[s.word[k]] = k;
      int p = -1, sy = -1, best_score = std::numeric_limits<int>::max();
      for (int start = 0; start < n; ++start) {
        if (done.count(std::abs(s.word[start]) - 1)) continue;
        auto rotated_position = [&](int letter) -> int {
          const auto it = place.find(letter);
          if (it == place.end()) throw Failure("schema: letter missing");
          return ((it->second - start) % n + n) % n;
        };
        const int qx = rotated_position(-s.word[start]);
        for (int k = 1; k < qx; ++k) {
          const int qk = rotated_position(-s.word[(start + k) % n]);
          if (qk < qx) continue;
          const bool first = !(k == 1 && qx == 2);
          const bool second = first ? (qk - qx - 1) + (qx - k - 1) > 0 : qk > 3;
          const int score = 1000 * (int(first) + int(second)) + (first ? qx - 2 : 0);
          if (score < best_score) best_score = score, p = start, sy = k;
        }
      }
      if (p < 0) {
        if (done.size() == std::size_t(2 * g)) break;
        throw Failure("schema " + word_text(s.word) + " has an unlinked letter");
      }
      std::vector<int> w = rotated(s.word, p);
      const int x = w[0], q = position(w, -x);
      if (!(sy == 1 && q == 2)) {
        // x B y C x^-1 D y^-1 E: diagonal d from after x to before x^-1, glued along y, gives
        // x d x^-1 D C d^-1 B E.
        const int y = w[sy], qy = position(w, -y), slot = std::abs(y) - 1, d = slot + 1;
        std::vector<int> predicted{x, d, -x};
        append(predicted, w, q + 1, qy);
        append(predicted, w, sy + 1, q);
        predicted.push_back(-d);
        append(predicted, w, 1, sy);
        append(predicted, w, qy + 1, n);
        s = paste(s, (1 + p) % n, (q + p) % n, slot, predicted);
      }
      // x d x^-1 F d^-1 G: diagonal e from before x^-1 to after d^-1, glued along x, gives
      // F d^-1 e^-1 d e G.
      p = position(s.word, x);
      w = rotated(s.word, p);
      if (w[2] != -x) throw Failure("schema " + word_text(s.word) + " lost the x d x^-1 pattern");
      const int d = w[1], qd = position(w, -d);
      if (qd == 3) {
        blocks.push_back({x, d});
      } else {
        const int slot = std::abs(x) - 1, e = slot + 1;
        std::vector<int> predicted;
        append(predicted, w, 3, qd);
        for (int letter : {-d, -e, d, e}) predicted.push_back(letter);
        append(predicted, w, qd + 1, n);
        s = paste(s, (2 + p) % n, (qd + 1 + p) % n, slot, predicted);
        blocks.push_back({-d, -e});
      }
      done.insert(std::abs(blocks.back().first) - 1);
      done.insert(std::abs(blocks.back().second) - 1);
    }

    // 7b. Shorten. Cut-and-paste lengthens loops (each diagonal runs along the sides it
    // replaces), and long generators have translation lengths over 15 at genus 5, out of reach
    // of double precision in the Fuchsian group. The other 2g - 1 loops cut the surface into an
    // annulus that this loop crosses from a corner on one boundary to a corner on the other; any
    // simple path between the same two corners gives the same schema, so the shortest one may
    // replace it. It differs from the old loop by twists about the annulus' core (for b_i that is
    // a_i, and vice versa), so alternating over the two loops of a handle acts like Euclid's
    // algorithm on the pair. A path is kept only when shorter.
    auto loop_length = [&](const std::vector<Index>& path) {
      double l = 0;
      for (Index h : path) l += R.r.lengths[HalfedgeMesh::edge(h)];
      return l;
    };
    auto wedge = [&](Index out) {  // the halfedges leaving the base between the walls around `out`
      std::vector<Index> w{out};
      for (Index h = m.next_outgoing(out); h != out && !R.wall[HalfedgeMesh::edge(h)]; h = m.next_outgoing(h)) w.push_back(h);
      for (Index h = m.prev_outgoing(out); h != out && !R.wall[HalfedgeMesh::edge(h)]; h = m.prev_outgoing(h)) w.push_back(h);
      return w;
    };
    {
      const std::vector<int> word_before = schema().word;
      // A loop is routed again only when another one changed since its last routing: with the
      // same walls the search would find the same path.
      int version = 0;
      std::vector<int> routed_at(2 * g, -1);
      // An unbounded route may search the whole annulus, so a pass costs up to 2g times the mesh;
      // from genus 8 on (16 meshes a pass) each loop is rerouted within a band of rings around
      // itself instead, which finds the local shortcuts but not a far-away twist.
      constexpr int kBandedShorteningGenus = 8, kShorteningBand = 16;
      const bool banded = g >= kBandedShorteningGenus;
      for (int pass = 0; pass < 3; ++pass) {
        bool shortened = false;
        for (int slot = 0; slot < 2 * g; ++slot) {
          if (routed_at[slot] == version) continue;
          const std::vector<Index> old = loops[slot];
          R.lower(old);
          R.blocked[base] = 1;
          const std::vector<Index> sources = wedge(old.front());
          std::vector<Index> targets;
          for (Index h : wedge(HalfedgeMesh::twin(old.back()))) targets.push_back(HalfedgeMesh::twin(h));
          std::vector<Index> around;
          if (banded) for (Index h : old) around.push_back(m.head(h));
          std::vector<Index> path = R.route(sources, targets, around, banded ? kShorteningBand : 0);
          if (!path.empty() && loop_length(path) < (1 - 1e-9) * loop_length(old)) {
            loops[slot] = std::move(path);
            shortened = true;
            ++version;
          }
          routed_at[slot] = version;
          R.raise(loops[slot]);
        }
        if (!shortened) break;
      }
      R.forget_hops();
      const Schema after = schema();
      if (!cyclically_equal(after.word, word_before))
        throw Failure("shortening the loops changed the schema " + word_text(word_before) + " into " + word_text(after.word));
    }

    // 8. Name the loops in the order their blocks appear on the boundary.
    const Schema s = schema();
    int start = -1;
    for (int k = 0; k < n && start < 0; ++k)
      for (const auto& [a, b] : blocks)
        if (s.word[k] == a && s.word[(k + 1) % n] == b && s.word[(k + 2) % n] == -a && s.word[(k + 3) % n] == -b)
          start = k;
    if (start < 0) throw Failure("final schema " + word_text(s.word) + " is not a product of commutators");
    const std::vector<int> w = rotated(s.word, start);
    const std::vector<std::string> names = generator_names(g);
    for (int k = 0; k < n / 2; ++k) {
      const int letter = w[4 * (k / 2) + k % 2];
      SurfaceLoop loop;
      loop.vertices.push_back(base);
      for (Index h : loops[std::abs(letter) - 1]) {
        loop.halfedges.push_back(h);
        loop.vertices.push_back(m.head(h));
        loop.length += R.r.lengths[HalfedgeMesh::edge(h)];
      }
      result.loops.push_back(letter > 0 ? loop : reversed(loop));
      result.names.push_back(names[k]);
    }
    result.refined = std::move(R.r);
  } catch (const Failure& failure) {
    return fail(CanonicalBasisStatus::Failed, failure.what());
  }

  // 9. Independent verification before anything is returned as canonical.
  const HalfedgeMesh& rm = result.refined.mesh;
  if (const std::string defect = loop_system_defect(rm, result.loops, base); !defect.empty())
    return fail(CanonicalBasisStatus::Failed, defect);
  const CutReading reading = read_cut_along_loops(rm, result.loops, result.names, base);
  if (reading.euler_characteristic != 1 || reading.boundary_loop_count != 1 || reading.component_count != 1)
    return fail(CanonicalBasisStatus::Failed, "cutting along the loops does not leave one disk");
  if (reading.word_string != relation_string(g))
    return fail(CanonicalBasisStatus::Failed, "the cut boundary reads " + reading.word_string);
  const std::vector<std::vector<int>> intersections = algebraic_intersection_matrix(rm, result.loops);
  for (int i = 0; i < 2 * g; ++i)
    for (int j = i + 1; j < 2 * g; ++j) {
      const int expected = (i % 2 == 0 && j == i + 1) ? 1 : 0;
      const int got = intersections[i][j];
      if (got != expected)
        return fail(CanonicalBasisStatus::Failed, "<" + result.names[i] + ", " + result.names[j] + "> = " +
                                                      std::to_string(got) + ", expected " + std::to_string(expected));
    }
  return result;
}

}  // namespace erlangen
