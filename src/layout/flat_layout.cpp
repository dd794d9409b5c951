#include "erlangen/layout/flat_layout.hpp"

#include "erlangen/mesh/surgery.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/layout/face_walk.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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
    layout.halfedge_frame[hp] =
        layout.halfedge_frame[hn] * affine_translation({lb, 0}) * affine_rotation(std::numbers::pi - at_c);
    for (Index g : {h, hn, hp}) {
      const Index v = disk.tail(g);
      if (placed[v]) continue;
      layout.position[v] = layout.halfedge_frame[g].topRightCorner<2, 1>();
      placed[v] = 1;
    }
  };
  const Index root = central_face(disk);
  set_face_frames(disk.face_halfedge(root), Eigen::Matrix3d::Identity());
  for_each_face_breadth_first(disk, root, [&](Index h, Index t) {
    set_face_frames(t,
                    layout.halfedge_frame[h] * affine_translation({length(h), 0}) * affine_rotation(std::numbers::pi));
  });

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

Quad inverse_root(Quad x) { return quad_inverse_sqrt(x); }
long double inverse_root(long double x) { return 1 / std::sqrt(x); }
double inverse_root(double x) { return 1 / std::sqrt(x); }
template <typename Real>
Real absolute(Real x) {
  return x < 0 ? -x : x;
}

// Twice the area of a triangle with sides a, b, c, by Kahan's ordering of Heron's formula
// (accurate for needles too).
template <typename Real>
Real twice_area(Real a, Real b, Real c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const Real product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0 ? product * inverse_root(product) / 2 : Real(0);
}

}  // namespace

template <typename Real>
FlatDevelopment<Real> develop_flat_disk(const HalfedgeMesh& disk, const std::function<Real(Index)>& length,
                                        Index root_face) {
  using Point = PlanarPoint<Real>;
  FlatDevelopment<Real> layout;
  const Index V = disk.vertex_count();
  layout.position.assign(V, Point::Zero());
  std::vector<char> placed(V, 0);
  // Places head(next h), the corner of face(h) opposite h, from tail(h) = a and head(h) = b:
  // along the placed edge's unit direction e by the law of cosines, to its left by the height,
  // both from the metric. Only e comes from the placed points, so every triangle has its exact
  // size and errors stay rigid motions; scaling the placed edge instead (no square root) lets
  // scale errors travel, and a strip shrinking by e^-46 amplified them to O(1) (the test).
  auto place_opposite = [&](Index h) {
    const Index w = disk.head(disk.next(h));
    if (placed[w]) return;
    const Point& a = layout.position[disk.tail(h)];
    const Point d = layout.position[disk.head(h)] - a;
    const Real l = length(h), to_head = length(disk.next(h)), to_tail = length(disk.prev(h));
    const Real inverse_l = 1 / l;
    const Real along = (l * l + to_tail * to_tail - to_head * to_head) * inverse_l / 2;
    const Real height = twice_area(l, to_head, to_tail) * inverse_l;
    const Real inverse = inverse_root(Real(d.squaredNorm()));
    const Real ex = d.x() * inverse, ey = d.y() * inverse;
    layout.position[w] = Point(a.x() + along * ex - height * ey, a.y() + along * ey + height * ex);
    placed[w] = 1;
  };
  const Index first = disk.face_halfedge(root_face);
  layout.position[disk.tail(first)] = Point::Zero();
  layout.position[disk.head(first)] = Point(length(first), 0);
  placed[disk.tail(first)] = placed[disk.head(first)] = 1;
  place_opposite(first);
  for_each_face_breadth_first(disk, root_face, [&](Index, Index into) { place_opposite(into); });

  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    // |d - l| / l = |d^2 - l^2| / (l (d + l)), to first order |d^2 - l^2| / 2 l^2 (no root).
    const Real l = length(disk.is_boundary_halfedge(h) ? HalfedgeMesh::twin(h) : h), l2 = l * l;
    const Real d2 = (layout.position[disk.tail(h)] - layout.position[disk.head(h)]).squaredNorm();
    layout.max_relative_edge_error =
        std::max(layout.max_relative_edge_error, double(absolute(Real(d2 - l2)) / (2 * l2)));
  }
  return layout;
}

template FlatDevelopment<double> develop_flat_disk(const HalfedgeMesh&, const std::function<double(Index)>&, Index);
template FlatDevelopment<long double> develop_flat_disk(const HalfedgeMesh&, const std::function<long double(Index)>&,
                                                        Index);
template FlatDevelopment<Quad> develop_flat_disk(const HalfedgeMesh&, const std::function<Quad(Index)>&, Index);

QuadFlatLayout layout_flat_disk_quad(const HalfedgeMesh& disk, const std::function<Quad(Index)>& length) {
  return develop_flat_disk<Quad>(disk, length, central_face(disk));
}

}  // namespace erlangen
