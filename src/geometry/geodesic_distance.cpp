#include "erlangen/geometry/geodesic_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace erlangen {

namespace {

// The distance at k of triangle (i, j, k) with sides c = |ij|, b = |ik|, a = |jk|, from a point
// source at distances di from i and dj from j on the far side of ij.
double unfolded_distance(double di, double dj, double a, double b, double c) {
  const double along_edges = std::min(di + b, dj + a);
  // i = (0, 0), j = (c, 0), k above the line, the source s below it.
  const double xk = (b * b + c * c - a * a) / (2 * c);
  const double yk2 = b * b - xk * xk;
  const double xs = (di * di + c * c - dj * dj) / (2 * c);
  const double ys2 = di * di - xs * xs;
  if (!(yk2 > 0) || !(ys2 >= 0)) return along_edges;  // a flat triangle, or di, dj not from one point source
  const double yk = std::sqrt(yk2), ys = -std::sqrt(ys2);
  // Where the segment s -> k crosses the line of ij.
  const double x = xs + (xk - xs) * (-ys) / (yk - ys);
  if (x < 0 || x > c) return along_edges;
  return std::min(along_edges, std::hypot(xk - xs, yk - ys));
}

}  // namespace

std::vector<double> fast_marching_distance(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, Index source) {
  if (source < 0 || source >= mesh.vertex_count())
    throw std::invalid_argument("fast_marching_distance: source vertex " + std::to_string(source) + " out of range");
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(mesh.vertex_count(), infinity);
  std::vector<char> done(mesh.vertex_count(), 0);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[source] = 0;
  queue.push({0.0, source});
  auto offer = [&](Index w, double d) {
    if (!done[w] && d < distance[w]) {
      distance[w] = d;
      queue.push({d, w});
    }
  };
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (done[v] || d > distance[v]) continue;
    done[v] = 1;
    // Every triangle (v, w, k) with w done gives k a candidate; so does every edge (v, w).
    const Index first = mesh.vertex_halfedge(v);
    Index h = first;
    do {
      const Index w = mesh.head(h);
      offer(w, d + lengths[HalfedgeMesh::edge(h)]);
      for (const Index g : {h, HalfedgeMesh::twin(h)}) {  // the faces on both sides of v w
        if (mesh.is_boundary_halfedge(g)) continue;
        const Index k = mesh.tail(mesh.prev(g));
        const Index i = mesh.tail(g), j = mesh.head(g);
        if (!done[i] || !done[j] || done[k]) continue;
        offer(k, unfolded_distance(distance[i], distance[j], lengths[HalfedgeMesh::edge(mesh.next(g))],
                                   lengths[HalfedgeMesh::edge(mesh.prev(g))], lengths[HalfedgeMesh::edge(g)]));
      }
      h = mesh.next_outgoing(h);
    } while (h != first);
  }
  return distance;
}

}  // namespace erlangen
