#include "erlangen/layout/hyperbolic_layout.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/hyperbolic/poincare.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

namespace erlangen {

double minkowski_dot(const HyperboloidPoint& a, const HyperboloidPoint& b) { return a.x() * b.x() + a.y() * b.y() - a.z() * b.z(); }

std::complex<double> hyperboloid_to_poincare(const HyperboloidPoint& p) {
  return {p.x() / (1 + p.z()), p.y() / (1 + p.z())};
}

HyperboloidPoint poincare_to_hyperboloid(std::complex<double> z) {
  const double r2 = std::norm(z);
  return HyperboloidPoint(2 * z.real(), 2 * z.imag(), 1 + r2) / (1 - r2);
}

double hyperbolic_distance(const HyperboloidPoint& a, const HyperboloidPoint& b) {
  // In the Poincaré disk: the Minkowski chord <a - b, a - b> cancels badly away from the origin.
  return hyperbolic::distance(hyperbolic::PoincarePoint(hyperboloid_to_poincare(a)),
                              hyperbolic::PoincarePoint(hyperboloid_to_poincare(b)));
}


Eigen::Matrix3d lorentz_inverse(const Eigen::Matrix3d& f) {
  const Eigen::Matrix3d J = Eigen::Vector3d(1, 1, -1).asDiagonal();
  return J * f.transpose() * J;
}

Eigen::Matrix3d lorentz_translation_x(double d) {
  Eigen::Matrix3d m;
  m << std::cosh(d), 0, std::sinh(d), 0, 1, 0, std::sinh(d), 0, std::cosh(d);
  return m;
}

Eigen::Matrix3d lorentz_rotation(double theta) {
  Eigen::Matrix3d m;
  m << std::cos(theta), -std::sin(theta), 0, std::sin(theta), std::cos(theta), 0, 0, 0, 1;
  return m;
}


HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length) {
  HyperbolicLayout layout;
  const Index V = disk.vertex_count();
  layout.hyperboloid.assign(V, HyperboloidPoint::Zero());
  std::vector<char> placed(V, 0);

  // A central face: the last one reached by a breadth-first search from the boundary.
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

  // Frames: F(next h) = F(h) T(l_h) R(pi - angle at head(h)) within a face, and across an edge
  // F(twin h) = F(h) T(l_h) R(pi).
  layout.halfedge_frame.assign(disk.halfedge_count(), Eigen::Matrix3d::Zero());
  auto set_face_frames = [&](Index h, const Eigen::Matrix3d& frame_h) {
    const Index hn = disk.next(h), hp = disk.prev(h);
    const double la = length(h), lb = length(hn), lc = length(hp);
    // Angles at head(h) (opposite prev(h)) and at head(next h) (opposite h).
    const double at_b = corner_angle_from_lengths(lc, la, lb, Background::Hyperbolic);
    const double at_c = corner_angle_from_lengths(la, lb, lc, Background::Hyperbolic);
    layout.halfedge_frame[h] = frame_h;
    layout.halfedge_frame[hn] = frame_h * lorentz_translation_x(la) * lorentz_rotation(std::numbers::pi - at_b);
    layout.halfedge_frame[hp] = layout.halfedge_frame[hn] * lorentz_translation_x(lb) * lorentz_rotation(std::numbers::pi - at_c);
    for (Index g : {h, hn, hp}) {
      const Index v = disk.tail(g);
      if (placed[v]) continue;
      layout.hyperboloid[v] = layout.halfedge_frame[g].col(2);
      placed[v] = 1;
    }
  };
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
      set_face_frames(t, layout.halfedge_frame[h] * lorentz_translation_x(length(h)) * lorentz_rotation(std::numbers::pi));
      queue.push(g);
    }
  }

  // Re-centre: the boost taking the normalized centre of mass to (0, 0, 1).
  HyperboloidPoint centre = HyperboloidPoint::Zero();
  for (const auto& p : layout.hyperboloid) centre += p;
  centre /= std::sqrt(-minkowski_dot(centre, centre));
  const HyperboloidPoint origin(0, 0, 1);
  if ((centre - origin).norm() > 1e-12) {
    // Frame at the centre pointing away from the origin, mapped to the frame at the origin
    // pointing in the same spatial direction, then continued: a pure boost.
    const HyperboloidPoint towards = HyperboloidPoint(centre.x(), centre.y(), 0).normalized();
    const Eigen::Matrix3d from = [&] {
      Eigen::Matrix3d m;
      const double s = std::sqrt(centre.x() * centre.x() + centre.y() * centre.y());
      m.col(0) = HyperboloidPoint(towards.x() * centre.z(), towards.y() * centre.z(), s);  // tangent at centre
      m.col(1) = HyperboloidPoint(-towards.y(), towards.x(), 0);
      m.col(2) = centre;
      return m;
    }();
    Eigen::Matrix3d to;
    to.col(0) = HyperboloidPoint(towards.x(), towards.y(), 0);
    to.col(1) = HyperboloidPoint(-towards.y(), towards.x(), 0);
    to.col(2) = origin;
    const Eigen::Matrix3d boost = to * lorentz_inverse(from);
    for (auto& p : layout.hyperboloid) p = boost * p;
    for (auto& f : layout.halfedge_frame)
      if (f(2, 2) != 0) f = boost * f;
  }
  layout.poincare.resize(V);
  for (Index v = 0; v < V; ++v) layout.poincare[v] = hyperboloid_to_poincare(layout.hyperboloid[v]);
  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double l = length(disk.is_boundary_halfedge(h) ? HalfedgeMesh::twin(h) : h);
    const double d = hyperbolic_distance(layout.hyperboloid[disk.tail(h)], layout.hyperboloid[disk.head(h)]);
    layout.max_relative_edge_error = std::max(layout.max_relative_edge_error, std::abs(d - l) / l);
  }
  return layout;
}

}  // namespace erlangen
