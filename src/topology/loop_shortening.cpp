#include "erlangen/topology/loop_shortening.hpp"

#include "erlangen/topology/basis_check.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace erlangen {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Shortest paths from the base out of one wedge and back into another, through vertices no
// other loop uses. Scratch arrays are kept between calls and reset only where they were touched.
class AnnulusRouter {
 public:
  AnnulusRouter(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, Index base)
      : mesh_(mesh),
        lengths_(lengths),
        base_(base),
        distance_(std::size_t(mesh.vertex_count()), kInfinity),
        parent_(std::size_t(mesh.vertex_count()), kInvalidIndex),
        arrival_(std::size_t(mesh.vertex_count()), kInvalidIndex) {}

  // The shortest path leaving the base by a halfedge of `out` and returning by one of `in`
  // (halfedges into the base), avoiding `blocked` vertices; empty when there is none.
  std::vector<Index> route(const std::vector<Index>& out, const std::vector<Index>& in,
                           const std::vector<char>& blocked) {
    for (Index h : in) arrival_[std::size_t(mesh_.tail(h))] = h;
    using Entry = std::pair<double, Index>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (Index h : out) {
      const Index v = mesh_.head(h);
      if (blocked[std::size_t(v)]) continue;
      relax(v, h, length(h), queue);
    }
    double best = kInfinity;
    Index best_last = kInvalidIndex;
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance_[std::size_t(v)]) continue;
      if (d >= best) break;
      if (const Index h = arrival_[std::size_t(v)]; h != kInvalidIndex) {
        // Returning along the edge it left by would not be a loop.
        const bool same_edge = mesh_.tail(parent_[std::size_t(v)]) == base_ &&
                               HalfedgeMesh::edge(parent_[std::size_t(v)]) == HalfedgeMesh::edge(h);
        if (!same_edge && d + length(h) < best) best = d + length(h), best_last = h;
      }
      const Index start = mesh_.vertex_halfedge(v);
      Index h = start;
      do {
        const Index w = mesh_.head(h);
        if (!blocked[std::size_t(w)]) relax(w, h, d + length(h), queue);
        h = mesh_.next_outgoing(h);
      } while (h != start);
    }
    std::vector<Index> path;
    if (best_last != kInvalidIndex) {
      path.push_back(best_last);
      for (Index v = mesh_.tail(best_last);;) {
        const Index h = parent_[std::size_t(v)];
        path.push_back(h);
        if (mesh_.tail(h) == base_) break;
        v = mesh_.tail(h);
      }
      std::reverse(path.begin(), path.end());
    }
    for (Index v : touched_) distance_[std::size_t(v)] = kInfinity, parent_[std::size_t(v)] = kInvalidIndex;
    touched_.clear();
    for (Index h : in) arrival_[std::size_t(mesh_.tail(h))] = kInvalidIndex;
    return path;
  }

  double length(Index h) const { return lengths_[HalfedgeMesh::edge(h)]; }

 private:
  template <typename Queue>
  void relax(Index v, Index via, double d, Queue& queue) {
    if (!(d < distance_[std::size_t(v)])) return;
    if (distance_[std::size_t(v)] == kInfinity) touched_.push_back(v);
    distance_[std::size_t(v)] = d;
    parent_[std::size_t(v)] = via;
    queue.push({d, v});
  }

  const HalfedgeMesh& mesh_;
  const EdgeData<double>& lengths_;
  Index base_;
  std::vector<double> distance_;
  std::vector<Index> parent_;   // the halfedge a vertex was reached by
  std::vector<Index> arrival_;  // per vertex: a halfedge from it into the base, allowed as the last step
  std::vector<Index> touched_;
};

SurfaceLoop loop_of(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, const std::vector<Index>& path) {
  SurfaceLoop loop;
  loop.vertices.push_back(mesh.tail(path.front()));
  for (Index h : path) {
    loop.halfedges.push_back(h);
    loop.vertices.push_back(mesh.head(h));
    loop.length += lengths[HalfedgeMesh::edge(h)];
  }
  return loop;
}

double total_length(const std::vector<SurfaceLoop>& loops, const EdgeData<double>& lengths) {
  double total = 0;
  for (const SurfaceLoop& loop : loops)
    for (Index h : loop.halfedges) total += lengths[HalfedgeMesh::edge(h)];
  return total;
}

}  // namespace

LoopShortening shorten_loops(const CanonicalBasis& basis, const EdgeData<double>& lengths,
                             const LoopShorteningOptions& options) {
  if (basis.status != CanonicalBasisStatus::Ok)
    throw std::invalid_argument("shorten_loops: the basis was not computed");
  const HalfedgeMesh& mesh = basis.refined.mesh;
  if (!lengths.fits(mesh)) throw std::invalid_argument("shorten_loops: the lengths do not fit the refined mesh");
  const Index base = basis.base_vertex;
  LoopShortening result;
  result.loops = basis.loops;
  result.total_length_before = total_length(basis.loops, lengths);

  // Per vertex: how many loops pass through it (the base excluded); per edge at the base: 1 when
  // a loop leaves or enters by it (a wall between two wedges).
  std::vector<int> users(std::size_t(mesh.vertex_count()), 0);
  EdgeData<char> wall(mesh, 0);
  auto mark = [&](const SurfaceLoop& loop, int delta) {
    for (std::size_t k = 1; k + 1 < loop.vertices.size(); ++k) users[std::size_t(loop.vertices[k])] += delta;
    wall[HalfedgeMesh::edge(loop.halfedges.front())] = char(delta > 0);
    wall[HalfedgeMesh::edge(loop.halfedges.back())] = char(delta > 0);
  };
  for (const SurfaceLoop& loop : result.loops) mark(loop, +1);
  // The halfedges leaving the base between the two walls around `out`.
  auto wedge = [&](Index out) {
    std::vector<Index> w{out};
    for (Index h = mesh.next_outgoing(out); h != out && !wall[HalfedgeMesh::edge(h)]; h = mesh.next_outgoing(h))
      w.push_back(h);
    for (Index h = mesh.prev_outgoing(out); h != out && !wall[HalfedgeMesh::edge(h)]; h = mesh.prev_outgoing(h))
      w.push_back(h);
    return w;
  };
  AnnulusRouter router(mesh, lengths, base);
  std::vector<char> blocked(std::size_t(mesh.vertex_count()), 0);
  // A loop's search depends only on the other loops (its blocked vertices and the walls of its
  // wedges, which hold its own ends whatever they are), so when none of them changed since it was
  // last routed it would find the same path again: it is skipped. Each route searches about
  // the whole surface (a loop's length exceeds the radius of a disk of the surface's area).
  std::vector<int> routed_at(result.loops.size(), -1);   // the replacement count when last routed
  std::vector<int> changed_at(result.loops.size(), -1);  // the replacement count when last replaced
  int replacements = 0;
  for (; result.passes < options.max_passes;) {
    ++result.passes;
    bool shortened = false;
    for (std::size_t i = 0; i < result.loops.size(); ++i) {
      SurfaceLoop& loop = result.loops[i];
      bool due = routed_at[i] < 0;  // never routed, or another loop replaced since
      for (std::size_t j = 0; j < result.loops.size(); ++j) due = due || (j != i && changed_at[j] > routed_at[i]);
      if (!due) continue;
      routed_at[i] = replacements;
      mark(loop, -1);
      for (Index v = 0; v < mesh.vertex_count(); ++v) blocked[std::size_t(v)] = users[std::size_t(v)] > 0;
      blocked[std::size_t(base)] = 1;
      std::vector<Index> in;
      for (Index h : wedge(HalfedgeMesh::twin(loop.halfedges.back()))) in.push_back(HalfedgeMesh::twin(h));
      const std::vector<Index> path = router.route(wedge(loop.halfedges.front()), in, blocked);
      double old_length = 0, new_length = 0;
      for (Index h : loop.halfedges) old_length += router.length(h);
      for (Index h : path) new_length += router.length(h);
      if (!path.empty() && new_length < (1 - 1e-9) * old_length) {
        loop = loop_of(mesh, basis.refined.lengths, path);
        ++result.replaced;
        changed_at[i] = ++replacements;
        routed_at[i] = replacements;
        shortened = true;
      }
      mark(loop, +1);
    }
    if (!shortened) break;
  }

  // Independent checks, as canonical_basis() runs them on its own result.
  bool ok = loop_system_defect(mesh, result.loops, base).empty();
  if (ok) {
    const CutReading reading = read_cut_along_loops(mesh, result.loops, basis.names, base);
    ok = reading.euler_characteristic == 1 && reading.boundary_loop_count == 1 && reading.component_count == 1 &&
         reading.word_string == relation_string(basis.genus);
  }
  if (ok) {
    const std::vector<std::vector<int>> intersections = algebraic_intersection_matrix(mesh, result.loops);
    for (int i = 0; ok && i < int(result.loops.size()); ++i)
      for (int j = i + 1; ok && j < int(result.loops.size()); ++j)
        ok = intersections[i][j] == ((i % 2 == 0 && j == i + 1) ? 1 : 0);
  }
  if (!ok) {
    result.loops = basis.loops;
    result.verified = false;
  }
  result.total_length_after = total_length(result.loops, lengths);
  return result;
}

}  // namespace erlangen
