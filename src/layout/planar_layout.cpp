#include "erlangen/layout/planar_layout.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace erlangen {

PlanarLayout layout_planar_disk(const HalfedgeMesh& disk, const EdgeData<double>& lengths) {
  PlanarLayout layout;
  const Index V = disk.vertex_count();
  layout.positions.assign(V, Eigen::Vector2d::Zero());
  if (disk.face_count() == 0) return layout;
  std::vector<char> placed(V, 0);
  std::vector<char> face_done(disk.face_count(), 0);
  auto length = [&](Index h) { return lengths[HalfedgeMesh::edge(h)]; };

  // Apex of the face of h (counter-clockwise) over the placed edge tail(h) -> head(h).
  auto place_apex = [&](Index h) {
    const Index a = disk.tail(h), b = disk.head(h), c = disk.tail(disk.prev(h));
    if (placed[c]) return;
    const double alpha = corner_angle_from_lengths(length(disk.next(h)), length(disk.prev(h)), length(h));
    const Eigen::Vector2d ab = (layout.positions[b] - layout.positions[a]).normalized();
    const Eigen::Vector2d rotated(std::cos(alpha) * ab.x() - std::sin(alpha) * ab.y(),
                                  std::sin(alpha) * ab.x() + std::cos(alpha) * ab.y());
    layout.positions[c] = layout.positions[a] + length(disk.prev(h)) * rotated;
    placed[c] = 1;
  };

  // The root: the face farthest from the boundary (the last one a breadth-first search from the
  // boundary reaches), as in layout_hyperbolic_disk. Rounding then spreads outwards: for the
  // punctured sphere the faces far from the boundary are the smallest, and each face's error
  // comes from faces no larger than itself.
  Index root = 0;
  {
    std::vector<char> seen(disk.face_count(), 0);
    std::queue<Index> queue;
    for (Index f = 0; f < disk.face_count(); ++f) {
      Index h = disk.face_halfedge(f);
      for (int k = 0; k < 3; ++k, h = disk.next(h))
        if (disk.is_boundary_halfedge(HalfedgeMesh::twin(h)) && !seen[f]) seen[f] = 1, queue.push(f);
    }
    if (queue.empty()) queue.push(0), seen[0] = 1;
    while (!queue.empty()) {
      root = queue.front();
      queue.pop();
      Index h = disk.face_halfedge(root);
      for (int k = 0; k < 3; ++k, h = disk.next(h)) {
        const Index g = disk.face(HalfedgeMesh::twin(h));
        if (g != kInvalidIndex && !seen[g]) seen[g] = 1, queue.push(g);
      }
    }
  }
  const Index h0 = disk.face_halfedge(root);
  layout.positions[disk.tail(h0)] = Eigen::Vector2d::Zero();
  layout.positions[disk.head(h0)] = Eigen::Vector2d(length(h0), 0);
  placed[disk.tail(h0)] = placed[disk.head(h0)] = 1;
  std::queue<Index> queue;  // halfedges whose face is reached over them
  queue.push(h0);
  face_done[root] = 1;
  while (!queue.empty()) {
    const Index h = queue.front();
    queue.pop();
    place_apex(h);
    Index g = h;
    for (int k = 0; k < 3; ++k, g = disk.next(g)) {
      const Index t = HalfedgeMesh::twin(g);
      const Index f = disk.face(t);
      if (f == kInvalidIndex || face_done[f]) continue;
      face_done[f] = 1;
      queue.push(t);
    }
  }

  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double d = (layout.positions[disk.head(h)] - layout.positions[disk.tail(h)]).norm();
    layout.max_relative_edge_error = std::max(layout.max_relative_edge_error, std::abs(d / lengths[e] - 1));
  }
  for (Index f = 0; f < disk.face_count(); ++f) {
    const Triangle t = disk.face_vertices(f);
    const Eigen::Vector2d u = layout.positions[t[1]] - layout.positions[t[0]];
    const Eigen::Vector2d w = layout.positions[t[2]] - layout.positions[t[0]];
    if (u.x() * w.y() - u.y() * w.x() <= 0) ++layout.flipped_faces;
  }
  return layout;
}

}  // namespace erlangen
