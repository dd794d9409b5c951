#include "canonical_basis_routes.hpp"

#include <array>
#include <cstdlib>
#include <limits>
#include <unordered_map>

namespace erlangen::basis_detail {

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

std::vector<Index> wedge_after(const Refiner& R, Index first) {
  std::vector<Index> wedge;
  for (Index h = R.r.mesh.next_outgoing(first); !R.wall[HalfedgeMesh::edge(h)] && h != first;
       h = R.r.mesh.next_outgoing(h))
    wedge.push_back(h);
  return wedge;
}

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
    // Not a structured binding: the lambda below captures d and v, which clang before 16 cannot
    // (scripts/tsan.sh builds with clang 14).
    const auto popped = a.pop();
    const double d = popped.first;
    const Index v = popped.second;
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

std::vector<std::vector<Index>> medial_rays(Refiner& R, Index base, int count,
                                            const std::function<Index(int)>& corner) {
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

}  // namespace erlangen::basis_detail
