// The mesh the canonical basis is built on (canonical_basis.cpp): the input under edge splits,
// with the maps back to the input, the walls and blocked vertices of the current loop system,
// and the searches that route new loops between the walls. Internal to src/topology.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/topology/canonical_basis.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace erlangen::basis_detail {

// A step of the construction that cannot be completed; canonical_basis() reports it as Failed
// with the message (and a failed medial route falls back to a Tutte route first).
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Point = Eigen::Vector2d;
inline double cross2(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// The halfedge path of a Dijkstra search through free vertices: back along `parent` from the
// free vertex `end` to the blocked start, then the final halfedge `last` into the blocked end.
std::vector<Index> path_from_parents(const HalfedgeMesh& m, const std::vector<Index>& parent,
                                     const std::vector<char>& blocked, Index end, Index last);

// The input mesh under edge splits, with the maps back to the input and the wall/blocked flags
// of the current loop system: loop edges are walls, loop vertices (and the base) are blocked.
class Refiner {
 public:
  Refiner(const HalfedgeMesh& input, const EdgeData<double>& lengths);

  // Splits edge e at parameter s from tail(2e) in the flat metric of its triangles (Stewart's
  // theorem for the new edges); returns the new vertex. Edge e keeps its tail part,
  // edge_count() before the call becomes the other part. Corner positions, when tracked, are
  // interpolated: the split does not move anything in the plane.
  Index split(Index e, double s = 0.5);

  // Positions every corner (halfedge h: tail(h) in face(h)) by the Tutte embedding of the disk
  // the walls cut the surface into, so straight segments can be walked and inserted.
  void embed_corners();

  // Inserts the straight segment of the corner embedding from vertex `from` (inside the disk) to
  // the corner `to_corner` (a halfedge leaving the end vertex, on the disk's boundary) by
  // splitting every edge it crosses where it crosses it; returns its halfedges. Segments from
  // one inside point never cross each other, so rays inserted one after another stay disjoint,
  // and each runs straight rather than beside the previous one.
  std::vector<Index> straight_ray(Index from, Index to_corner);

  // Splits every non-wall edge at the given vertices whose both ends are blocked, so the disk
  // left by the walls has no chord and its interior stays connected.
  void split_chords(const std::vector<Index>& vertices);

  // A new path across the region left by the walls, from the corner of one of `from_corners` to
  // the corner of `to_corner` (halfedges with a face, leaving the vertex: the corner is the
  // wedge of faces between walls that contains their face), along a Tutte chord of that region.
  std::vector<Index> chord(const std::vector<Index>& from_corners, Index to_corner) const;

  // The cheapest path through free vertices from one of the `sources` halfedges (leaving a
  // blocked start) to one of the `targets` halfedges (entering a blocked end), each step h
  // costing cost(h) > 0. Bounded: it stops once no cheaper end can be found, and touches only the
  // vertices it reaches (the arrays in `search_` are reset through their touched list, never
  // cleared whole), so a route across a small region costs that region. When a free vertex has
  // several target halfedges the cheapest one is its end. Empty when no free path joins them.
  template <class Cost>
  std::vector<Index> cheapest_path(const Cost& cost, const std::vector<Index>& sources,
                                   const std::vector<Index>& targets) {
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
    if (best_vertex != kInvalidIndex)
      path = path_from_parents(m, a.parent, blocked, best_vertex, target_of.at(best_vertex));
    a.reset();
    return path;
  }

  // Shortest path through free vertices from one of the `sources` to one of the `targets` (as in
  // cheapest_path), kept a few rings away from the walls wherever there is room. A pure shortest
  // path hugs the walls, and a loop routed right beside another forces chord splits between
  // them; weighting each step by 1 + kRepulsion / hops^2, hops the ring distance to the walls
  // capped at kHopCap, keeps it a few rings away. The hop field is computed on the first call
  // and then kept up to date by raise() and lower() around the loops they change (a pass over
  // the whole mesh per call would make the hundreds of calls of a high genus quadratic), until
  // forget_hops().
  // With `band_width` > 0 the search keeps to the free vertices within that many rings of
  // `band_around` (see mark_band).
  std::vector<Index> route(const std::vector<Index>& sources, const std::vector<Index>& targets,
                           const std::vector<Index>& band_around = {}, int band_width = 0);

  // Sets band_ on the free vertices within `width` rings of the free ones among `from`, through
  // free vertices, and returns them (the caller clears band_ on them).
  std::vector<Index> mark_band(const std::vector<Index>& from, int width);
  void forget_hops() { hops_.clear(); }

  template <class Visit>
  void for_each_outgoing(Index v, const Visit& visit) const {
    const Index start = r.mesh.vertex_halfedge(v);
    Index h = start;
    do visit(h), h = r.mesh.next_outgoing(h);
    while (h != start);
  }

  // Makes the path a wall and blocks its vertices, then removes the chords this creates.
  void raise(const std::vector<Index>& path);

  // Undoes raise() for a path: its edges are walls no longer and its inner vertices are free again
  // (the edges split meanwhile stay split; the caller re-blocks the base).
  void lower(const std::vector<Index>& path);

  // The halfedges leaving v, in next_outgoing order from vertex_halfedge(v).
  std::vector<Index> outgoing_of(Index v) const;

  RefinedMesh r;
  std::vector<char> wall;
  std::vector<char> blocked;
  std::vector<Point> corner;  // per halfedge when tracked: its tail's position in the disk

  // Per-vertex arrays of a Dijkstra search, kept between searches: every entry is at its rest
  // value (infinity, kInvalidIndex) except those in `touched`, which reset() restores. A search
  // then costs the vertices it reaches, not the mesh (a high genus makes hundreds of searches).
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
      if (Index(dist.size()) < n)
        dist.resize(n, std::numeric_limits<double>::infinity()), parent.resize(n, kInvalidIndex);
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
  // (Not walking through the base matters: every loop ends there, 4g edges of it at least.)
  void update_hops(const std::vector<Index>& changed);

  // The hop field on `region` (in_region_ set on it, or the whole mesh) from its blocked
  // vertices and the values just outside it, by a bucketed breadth-first search.
  void settle_hops(const std::vector<Index>& region, bool whole);

  std::vector<char> in_region_;  // per vertex, 0 outside update_hops' region

  // Barycentric coordinates of p with respect to input face f, which must contain it (p a corner
  // of f, a point of one of f's edges, or a point inside f itself). \throw Failure otherwise.
  std::array<double, 3> bary_in(const SurfacePoint& p, Index f) const;

  const HalfedgeMesh& input_;
};

}  // namespace erlangen::basis_detail
