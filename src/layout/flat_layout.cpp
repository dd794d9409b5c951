#include "erlangen/layout/flat_layout.hpp"

#include "erlangen/mesh/surgery.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

namespace erlangen {

Eigen::Matrix3d affine_translation(const Eigen::Vector2d& t) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 2) = t.x();
  m(1, 2) = t.y();
  return m;
}

Eigen::Matrix3d affine_rotation(double theta) {
  Eigen::Matrix3d m;
  m << std::cos(theta), -std::sin(theta), 0, std::sin(theta), std::cos(theta), 0, 0, 0, 1;
  return m;
}

Eigen::Matrix3d rigid_inverse(const Eigen::Matrix3d& m) {
  Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity();
  const Eigen::Matrix2d rt = m.topLeftCorner<2, 2>().transpose();
  inverse.topLeftCorner<2, 2>() = rt;
  inverse.topRightCorner<2, 1>() = -rt * m.topRightCorner<2, 1>();
  return inverse;
}


FlatLayout layout_flat_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length) {
  FlatLayout layout;
  const Index V = disk.vertex_count();
  layout.position.assign(V, Eigen::Vector2d::Zero());
  std::vector<char> placed(V, 0);
  layout.halfedge_frame.assign(disk.halfedge_count(), Eigen::Matrix3d::Zero());

  // Within a face F(next h) = F(h) T(l_h) R(pi - angle at head(h)); across an edge
  // F(twin h) = F(h) T(l_h) R(pi), as in the hyperbolic layout.
  auto set_face_frames = [&](Index h, const Eigen::Matrix3d& frame_h) {
    const Index hn = disk.next(h), hp = disk.prev(h);
    const double la = length(h), lb = length(hn), lc = length(hp);
    const double at_b = corner_angle_from_lengths(lc, la, lb);
    const double at_c = corner_angle_from_lengths(la, lb, lc);
    layout.halfedge_frame[h] = frame_h;
    layout.halfedge_frame[hn] = frame_h * affine_translation({la, 0}) * affine_rotation(std::numbers::pi - at_b);
    layout.halfedge_frame[hp] = layout.halfedge_frame[hn] * affine_translation({lb, 0}) * affine_rotation(std::numbers::pi - at_c);
    for (Index g : {h, hn, hp}) {
      const Index v = disk.tail(g);
      if (placed[v]) continue;
      layout.position[v] = layout.halfedge_frame[g].topRightCorner<2, 1>();
      placed[v] = 1;
    }
  };
  const Index root = central_face(disk);
  std::vector<char> done(disk.face_count(), 0);
  std::queue<Index> queue;
  done[root] = 1;
  set_face_frames(disk.face_halfedge(root), Eigen::Matrix3d::Identity());
  queue.push(root);
  while (!queue.empty()) {
    const Index f = queue.front();
    queue.pop();
    Index h = disk.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = disk.next(h)) {
      const Index t = HalfedgeMesh::twin(h);
      const Index g = disk.face(t);
      if (g == kInvalidIndex || done[g]) continue;
      done[g] = 1;
      set_face_frames(t, layout.halfedge_frame[h] * affine_translation({length(h), 0}) * affine_rotation(std::numbers::pi));
      queue.push(g);
    }
  }

  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : layout.position) centre += p;
  centre /= double(std::max<Index>(V, 1));
  const Eigen::Matrix3d shift = affine_translation(-centre);
  for (Eigen::Vector2d& p : layout.position) p -= centre;
  for (Eigen::Matrix3d& frame : layout.halfedge_frame)
    if (frame(2, 2) != 0) frame = shift * frame;

  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double l = length(disk.is_boundary_halfedge(h) ? HalfedgeMesh::twin(h) : h);
    const double d = (layout.position[disk.tail(h)] - layout.position[disk.head(h)]).norm();
    layout.max_relative_edge_error = std::max(layout.max_relative_edge_error, std::abs(d - l) / l);
  }
  return layout;
}

namespace {

// Twice the area of a triangle with sides a, b, c, by Kahan's ordering of Heron's formula
// (accurate for needles too), in quad.
Quad twice_area(Quad a, Quad b, Quad c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const Quad product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0 ? product * quad_inverse_sqrt(product) / 2 : Quad(0);
}

}  // namespace

QuadFlatLayout layout_flat_disk_quad(const HalfedgeMesh& disk, const std::function<Quad(Index)>& length) {
  QuadFlatLayout layout;
  const Index V = disk.vertex_count();
  layout.position.assign(V, QuadPoint2::Zero());
  std::vector<char> placed(V, 0);
  // Places head(next h), the corner of face(h) opposite h, from tail(h) = a and head(h) = b:
  // along the placed edge's unit direction e by the law of cosines, to its left by the height,
  // both from the metric. Only e comes from the placed points, so every triangle has its exact
  // size and errors stay rigid motions; scaling the placed edge instead (no square root) lets
  // scale errors travel, and a strip shrinking by e^-46 amplified them to O(1) (the test).
  auto place_opposite = [&](Index h) {
    const Index w = disk.head(disk.next(h));
    if (placed[w]) return;
    const QuadPoint2& a = layout.position[disk.tail(h)];
    const QuadPoint2 d = layout.position[disk.head(h)] - a;
    const Quad l = length(h), to_head = length(disk.next(h)), to_tail = length(disk.prev(h));
    const Quad inverse_l = 1 / l;
    const Quad along = (l * l + to_tail * to_tail - to_head * to_head) * inverse_l / 2;
    const Quad height = twice_area(l, to_head, to_tail) * inverse_l;
    const Quad inverse = quad_inverse_sqrt(d.squaredNorm());
    const Quad ex = d.x() * inverse, ey = d.y() * inverse;
    layout.position[w] = QuadPoint2(a.x() + along * ex - height * ey, a.y() + along * ey + height * ex);
    placed[w] = 1;
  };
  const Index root = central_face(disk);
  const Index first = disk.face_halfedge(root);
  layout.position[disk.tail(first)] = QuadPoint2::Zero();
  layout.position[disk.head(first)] = QuadPoint2(length(first), 0);
  placed[disk.tail(first)] = placed[disk.head(first)] = 1;
  place_opposite(first);
  std::vector<char> done(disk.face_count(), 0);
  std::queue<Index> queue;
  done[root] = 1;
  queue.push(root);
  while (!queue.empty()) {
    const Index f = queue.front();
    queue.pop();
    Index h = disk.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = disk.next(h)) {
      const Index t = HalfedgeMesh::twin(h);
      const Index g = disk.face(t);
      if (g == kInvalidIndex || done[g]) continue;
      done[g] = 1;
      place_opposite(t);
      queue.push(g);
    }
  }

  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    // |d - l| / l = |d^2 - l^2| / (l (d + l)), to first order |d^2 - l^2| / 2 l^2 (no root).
    const Quad l = length(disk.is_boundary_halfedge(h) ? HalfedgeMesh::twin(h) : h), l2 = l * l;
    const Quad d2 = (layout.position[disk.tail(h)] - layout.position[disk.head(h)]).squaredNorm();
    layout.max_relative_edge_error = std::max(layout.max_relative_edge_error, std::abs(double(d2 - l2) / double(2 * l2)));
  }
  return layout;
}

}  // namespace erlangen
