// Dijkstra on the edge graph of a mesh under its edge lengths; shared by the topology stages.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace erlangen::detail {

struct ShortestPathTree {
  std::vector<double> distance;        // per vertex; infinity when unreachable
  std::vector<Index> parent_halfedge;  // per vertex: the tree halfedge ending at it (kInvalidIndex at the root)
};

inline ShortestPathTree shortest_path_tree(const HalfedgeMesh& mesh, const EdgeData<double>& length, Index source) {
  ShortestPathTree tree;
  tree.distance.assign(mesh.vertex_count(), std::numeric_limits<double>::infinity());
  tree.parent_halfedge.assign(mesh.vertex_count(), kInvalidIndex);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  tree.distance[source] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > tree.distance[v]) continue;
    const Index start = mesh.vertex_halfedge(v);
    Index h = start;
    do {
      const Index w = mesh.head(h);
      const double dw = d + length[HalfedgeMesh::edge(h)];
      if (dw < tree.distance[w]) {
        tree.distance[w] = dw;
        tree.parent_halfedge[w] = h;
        queue.push({dw, w});
      }
      h = mesh.next_outgoing(h);
    } while (h != start);
  }
  return tree;
}

}  // namespace erlangen::detail
