#include "erlangen/topology/soup_topology.hpp"

#include "erlangen/core/disjoint_sets.hpp"

#include <algorithm>
#include <numeric>
#include <queue>

namespace erlangen {

SoupEdges build_soup_edges(const std::vector<Triangle>& triangles, Index vertex_count) {
  const Index corner_count = 3 * Index(triangles.size());
  // Each corner's smaller and larger endpoint, once, in flat arrays (the hot loops below then
  // touch no triangle data).
  std::vector<Index> low(corner_count), high(corner_count);
  for (Index t = 0, c = 0; t < Index(triangles.size()); ++t)
    for (int k = 0; k < 3; ++k, ++c) {
      const Index a = triangles[t][k], b = triangles[t][k == 2 ? 0 : k + 1];
      low[c] = a < b ? a : b;
      high[c] = a < b ? b : a;
    }

  // Counting sort of the corners by their smaller endpoint, then a small sort per bucket.
  std::vector<Index> start(vertex_count + 1, 0);
  for (Index c = 0; c < corner_count; ++c)
    if (low[c] != high[c]) ++start[low[c] + 1];
  for (Index v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Index> order(start[vertex_count]);
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index c = 0; c < corner_count; ++c)
      if (low[c] != high[c]) order[fill[low[c]]++] = c;
  }

  SoupEdges result;
  result.corner_edge.assign(corner_count, kInvalidIndex);
  result.corners.reserve(order.size());
  result.corner_offsets.reserve(order.size() / 2 + 2);
  result.vertices.reserve(order.size() / 2 + 2);
  for (Index v = 0; v < vertex_count; ++v) {
    auto first = order.begin() + start[v], last = order.begin() + start[v + 1];
    // Buckets hold a vertex's few edges: insertion sort by (high, corner); a vertex of huge degree
    // (hostile files: one edge shared by a great many faces) a full sort, so no input is quadratic.
    const auto by_high_then_corner = [&](Index a, Index b) { return high[a] != high[b] ? high[a] < high[b] : a < b; };
    if (last - first > 32) std::sort(first, last, by_high_then_corner);
    for (auto it = first + (first != last); it < last && last - first <= 32; ++it) {
      const Index c = *it;
      auto hole = it;
      while (hole != first && (high[*(hole - 1)] > high[c] || (high[*(hole - 1)] == high[c] && *(hole - 1) > c))) {
        *hole = *(hole - 1);
        --hole;
      }
      *hole = c;
    }
    for (auto it = first; it != last;) {
      const Index other = high[*it];
      const Index e = Index(result.vertices.size());
      result.vertices.push_back({v, other});
      result.corner_offsets.push_back(Index(result.corners.size()));
      for (; it != last && high[*it] == other; ++it) {
        result.corners.push_back(*it);
        result.corner_edge[*it] = e;
      }
    }
  }
  result.corner_offsets.push_back(Index(result.corners.size()));
  return result;
}

Components face_components(const std::vector<Triangle>& triangles, const SoupEdges& edges) {
  const Index face_count = Index(triangles.size());
  DisjointSets sets(face_count);
  for (Index e = 0; e < edges.edge_count(); ++e)
    for (Index i = edges.corner_offsets[e] + 1; i < edges.corner_offsets[e + 1]; ++i)
      sets.unite(edges.corners[edges.corner_offsets[e]] / 3, edges.corners[i] / 3);
  std::vector<Index> root_component(face_count, kInvalidIndex);
  std::vector<Index> raw(triangles.size());
  std::vector<Index> counts;
  for (Index t = 0; t < face_count; ++t) {
    const Index r = sets.find(t);
    if (root_component[r] == kInvalidIndex) {
      root_component[r] = Index(counts.size());
      counts.push_back(0);
    }
    raw[t] = root_component[r];
    ++counts[raw[t]];
  }
  // Renumber by decreasing size (ties by first appearance) so "component 0" is the largest.
  std::vector<Index> by_size(counts.size());
  std::iota(by_size.begin(), by_size.end(), 0);
  std::stable_sort(by_size.begin(), by_size.end(), [&](Index a, Index b) { return counts[a] > counts[b]; });
  std::vector<Index> rank(counts.size());
  for (std::size_t i = 0; i < by_size.size(); ++i) rank[by_size[i]] = Index(i);
  Components result;
  result.face_component.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) result.face_component[t] = rank[raw[t]];
  result.face_counts.resize(counts.size());
  for (std::size_t c = 0; c < counts.size(); ++c) result.face_counts[rank[c]] = counts[c];
  return result;
}

Orientation orient_faces(const std::vector<Triangle>& triangles, const SoupEdges& edges) {
  const Index face_count = Index(triangles.size());
  Orientation result;
  result.flip.assign(face_count, 0);
  std::vector<char> visited(face_count, 0);
  std::vector<Index> region;  // faces reached from one seed, to choose the smaller flip set
  std::queue<Index> queue;
  auto tail = [&](Index c) { return triangles[c / 3][c % 3]; };
  for (Index seed = 0; seed < face_count; ++seed) {
    if (visited[seed]) continue;
    region.clear();
    visited[seed] = 1;
    queue.push(seed);
    while (!queue.empty()) {
      const Index t = queue.front();
      queue.pop();
      region.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const Index e = edges.corner_edge[3 * t + k];
        if (e == kInvalidIndex || edges.face_count(e) != 2) continue;
        const Index c0 = edges.corners[edges.corner_offsets[e]];
        const Index c1 = edges.corners[edges.corner_offsets[e] + 1];
        const Index other = (c0 / 3 == t) ? c1 / 3 : c0 / 3;
        if (other == t) continue;
        // Consistent neighbours traverse the shared edge in opposite directions.
        const bool same_direction = tail(c0) == tail(c1);
        const char wanted = char(result.flip[t] ^ (same_direction ? 1 : 0));
        if (!visited[other]) {
          visited[other] = 1;
          result.flip[other] = wanted;
          queue.push(other);
        } else if (result.flip[other] != wanted && result.orientable) {
          result.orientable = false;
          result.conflict_edge = e;
        }
      }
    }
    Index flipped = 0;
    for (Index t : region) flipped += result.flip[t];
    if (2 * flipped > Index(region.size()))
      for (Index t : region) result.flip[t] ^= 1;
  }
  for (Index t = 0; t < face_count; ++t) result.flip_count += result.flip[t];
  result.consistently_oriented = result.orientable && result.flip_count == 0;
  if (!result.orientable) {
    result.flip.assign(face_count, 0);
    result.flip_count = 0;
  }
  return result;
}

bool has_repeated_directed_edge(const std::vector<Triangle>& triangles, const SoupEdges& edges) {
  auto tail = [&](Index c) { return triangles[c / 3][c % 3]; };
  for (Index e = 0; e < edges.edge_count(); ++e) {
    Index forward = 0, backward = 0;
    for (Index i = edges.corner_offsets[e]; i < edges.corner_offsets[e + 1]; ++i)
      (tail(edges.corners[i]) == edges.vertices[e][0] ? forward : backward) += 1;
    if (forward > 1 || backward > 1) return true;
  }
  return false;
}

std::vector<Index> vertex_fan_counts(const std::vector<Triangle>& triangles, const SoupEdges& edges,
                                     Index vertex_count) {
  // Corners around one vertex belong to one fan when their triangles share an edge at it.
  const Index corner_count = 3 * Index(triangles.size());
  DisjointSets sets(corner_count);
  auto corner_at = [&](Index t, Index v) {
    for (int k = 0; k < 3; ++k)
      if (triangles[t][k] == v) return 3 * t + k;
    return kInvalidIndex;
  };
  for (Index e = 0; e < edges.edge_count(); ++e) {
    const Index first = edges.corners[edges.corner_offsets[e]] / 3;
    for (Index i = edges.corner_offsets[e] + 1; i < edges.corner_offsets[e + 1]; ++i) {
      const Index t = edges.corners[i] / 3;
      for (Index v : edges.vertices[e]) sets.unite(corner_at(first, v), corner_at(t, v));
    }
  }
  std::vector<Index> fans(vertex_count, 0);
  for (Index c = 0; c < corner_count; ++c) {
    const Index v = triangles[c / 3][c % 3];
    // A triangle repeating v has two corners at v; count the first only.
    if (corner_at(c / 3, v) != c) continue;
    if (sets.find(c) == c) ++fans[v];
  }
  return fans;
}

std::vector<BoundaryLoop> boundary_loops(const SoupEdges& edges, Index vertex_count) {
  DisjointSets sets(vertex_count);
  std::vector<Index> boundary;
  for (Index e = 0; e < edges.edge_count(); ++e) {
    if (edges.face_count(e) != 1) continue;
    boundary.push_back(e);
    sets.unite(edges.vertices[e][0], edges.vertices[e][1]);
  }
  std::vector<Index> loop_of_root(vertex_count, kInvalidIndex);
  std::vector<BoundaryLoop> loops;
  for (Index e : boundary) {
    const Index r = sets.find(edges.vertices[e][0]);
    if (loop_of_root[r] == kInvalidIndex) {
      loop_of_root[r] = Index(loops.size());
      loops.emplace_back();
    }
    loops[loop_of_root[r]].edges.push_back(e);
  }
  return loops;
}

std::vector<std::array<Index, 2>> duplicate_faces(const std::vector<Triangle>& triangles, const SoupEdges&) {
  // Faces with the same vertex set, found by sorting their sorted triples: O(n log n), where
  // comparing the faces around each edge pairwise would be quadratic in an edge's faces (one
  // triangle listed many times). Faces repeating a vertex are reported elsewhere.
  std::vector<std::pair<Triangle, Index>> keyed;
  keyed.reserve(triangles.size());
  for (Index t = 0; t < Index(triangles.size()); ++t) {
    Triangle key = triangles[std::size_t(t)];
    std::sort(key.begin(), key.end());
    if (key[0] == key[1] || key[1] == key[2]) continue;
    keyed.emplace_back(key, t);
  }
  std::sort(keyed.begin(), keyed.end());
  // Each repeated face with the first of its group, ordered by the repeated face.
  std::vector<std::array<Index, 2>> result;
  for (std::size_t i = 1, first = 0; i < keyed.size(); ++i) {
    if (keyed[i].first != keyed[first].first) {
      first = i;
      continue;
    }
    result.push_back({keyed[first].second, keyed[i].second});
  }
  std::sort(result.begin(), result.end(), [](auto& a, auto& b) { return a[1] < b[1]; });
  return result;
}

std::vector<Index> manifold_corner_twins(const SoupEdges& edges, Index corner_count) {
  std::vector<Index> twin(corner_count, kInvalidIndex);
  for (Index e = 0; e < edges.edge_count(); ++e) {
    if (edges.face_count(e) != 2) continue;
    const Index c0 = edges.corners[edges.corner_offsets[e]], c1 = edges.corners[edges.corner_offsets[e] + 1];
    twin[c0] = c1, twin[c1] = c0;
  }
  return twin;
}

}  // namespace erlangen
