#include "erlangen/topology/homotopy_basis.hpp"

#include "erlangen/core/disjoint_sets.hpp"

#include "mesh_dijkstra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace erlangen {

SurfaceLoop reversed(const SurfaceLoop& loop) {
  SurfaceLoop r;
  r.vertices.assign(loop.vertices.rbegin(), loop.vertices.rend());
  r.halfedges.reserve(loop.halfedges.size());
  for (auto it = loop.halfedges.rbegin(); it != loop.halfedges.rend(); ++it)
    r.halfedges.push_back(HalfedgeMesh::twin(*it));
  r.length = loop.length;
  return r;
}

std::string homotopy_basis_status_message(HomotopyBasisStatus status) {
  switch (status) {
    case HomotopyBasisStatus::Ok: return "ok";
    case HomotopyBasisStatus::NotClosed: return "the surface has boundary; take its double cover first";
    case HomotopyBasisStatus::InvalidBaseVertex: return "the base vertex is out of range";
    case HomotopyBasisStatus::NotConnected: return "the surface is not connected";
  }
  return "unknown status";
}

namespace {

// The double sweep's distances from the ends p, q of an approximate diameter.
struct DoubleSweep {
  std::vector<double> dp, dq;
};

DoubleSweep double_sweep(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  auto farthest = [](const std::vector<double>& d) {
    Index best = 0;
    for (Index v = 0; v < Index(d.size()); ++v)
      if (std::isfinite(d[v]) && d[v] > d[best]) best = v;
    return best;
  };
  const Index p = farthest(detail::shortest_path_tree(mesh, lengths, 0).distance);
  DoubleSweep sweep;
  sweep.dp = detail::shortest_path_tree(mesh, lengths, p).distance;
  sweep.dq = detail::shortest_path_tree(mesh, lengths, farthest(sweep.dp)).distance;
  return sweep;
}

Index most_central(const DoubleSweep& sweep) {
  Index best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (Index v = 0; v < Index(sweep.dp.size()); ++v) {
    const double value = std::max(sweep.dp[v], sweep.dq[v]);
    if (value < best_value) best_value = value, best = v;
  }
  return best;
}

}  // namespace

Index default_base_vertex(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  if (mesh.vertex_count() == 0) return kInvalidIndex;
  return most_central(double_sweep(mesh, lengths));
}

std::vector<Index> base_vertex_candidates(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, int count) {
  if (mesh.vertex_count() == 0 || count <= 0) return {};
  const DoubleSweep sweep = double_sweep(mesh, lengths);
  std::vector<Index> chosen{most_central(sweep)};
  const double central = 1.25 * std::max(sweep.dp[std::size_t(chosen[0])], sweep.dq[std::size_t(chosen[0])]);
  std::vector<double> nearest = detail::shortest_path_tree(mesh, lengths, chosen[0]).distance;
  while (Index(chosen.size()) < count) {
    Index next = kInvalidIndex;
    for (Index v = 0; v < mesh.vertex_count(); ++v) {
      const std::size_t i = std::size_t(v);
      if (!(std::max(sweep.dp[i], sweep.dq[i]) <= central) || !std::isfinite(nearest[i]) || !(nearest[i] > 0)) continue;
      if (next == kInvalidIndex || nearest[i] > nearest[std::size_t(next)]) next = v;
    }
    if (next == kInvalidIndex) break;
    chosen.push_back(next);
    const std::vector<double> d = detail::shortest_path_tree(mesh, lengths, next).distance;
    for (std::size_t i = 0; i < nearest.size(); ++i) nearest[i] = std::min(nearest[i], d[i]);
  }
  return chosen;
}

HomotopyBasis homotopy_basis(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                             const HomotopyBasisOptions& options) {
  HomotopyBasis result;
  auto fail = [&](HomotopyBasisStatus status, std::string detail = {}) {
    result.status = status;
    result.reason = homotopy_basis_status_message(status) + (detail.empty() ? "" : ": " + detail);
    return result;
  };
  if (mesh.boundary_loop_count() > 0) return fail(HomotopyBasisStatus::NotClosed);
  if (options.base_vertex && (*options.base_vertex < 0 || *options.base_vertex >= mesh.vertex_count()))
    return fail(HomotopyBasisStatus::InvalidBaseVertex, std::to_string(*options.base_vertex));
  result.base_vertex = options.base_vertex ? *options.base_vertex : default_base_vertex(mesh, lengths);
  const Index base = result.base_vertex;

  const auto spt = detail::shortest_path_tree(mesh, lengths, base);
  for (double d : spt.distance)
    if (!std::isfinite(d)) return fail(HomotopyBasisStatus::NotConnected);
  result.distance = VertexData<double>(spt.distance);
  result.tree_edge = EdgeData<char>(mesh, 0);
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (v != base) result.tree_edge[HalfedgeMesh::edge(spt.parent_halfedge[v])] = 1;

  // Dual maximum spanning tree by Kruskal: the longest loops are the ones kept out of the
  // generators, which is what makes the greedy system shortest (Erickson-Whittlesey, Lemma 3).
  std::vector<Index> candidates;
  std::vector<double> weight(mesh.edge_count(), 0.0);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    if (result.tree_edge[e]) continue;
    const Index h = HalfedgeMesh::edge_halfedge(e);
    weight[e] = spt.distance[mesh.tail(h)] + lengths[e] + spt.distance[mesh.head(h)];
    candidates.push_back(e);
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](Index a, Index b) { return weight[a] > weight[b]; });
  result.cotree_edge = EdgeData<char>(mesh, 0);
  DisjointSets faces(mesh.face_count());
  for (Index e : candidates) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    if (faces.unite(mesh.face(h), mesh.face(HalfedgeMesh::twin(h)))) result.cotree_edge[e] = 1;
    else result.generator_edges.push_back(e);
  }
  result.genus = int(result.generator_edges.size()) / 2;

  // Loops in order of increasing length, as the greedy system lists them.
  std::stable_sort(result.generator_edges.begin(), result.generator_edges.end(),
                   [&](Index a, Index b) { return weight[a] < weight[b]; });
  for (Index e : result.generator_edges) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    SurfaceLoop loop;
    std::vector<Index> to_tail;  // base -> tail(h), collected backwards
    for (Index v = mesh.tail(h); v != base; v = mesh.tail(spt.parent_halfedge[v]))
      to_tail.push_back(spt.parent_halfedge[v]);
    loop.halfedges.assign(to_tail.rbegin(), to_tail.rend());
    loop.halfedges.push_back(h);
    for (Index v = mesh.head(h); v != base; v = mesh.tail(spt.parent_halfedge[v]))
      loop.halfedges.push_back(HalfedgeMesh::twin(spt.parent_halfedge[v]));
    loop.vertices.push_back(base);
    for (Index g : loop.halfedges) {
      loop.vertices.push_back(mesh.head(g));
      loop.length += lengths[HalfedgeMesh::edge(g)];
    }
    result.loops.push_back(std::move(loop));
  }
  return result;
}

}  // namespace erlangen
