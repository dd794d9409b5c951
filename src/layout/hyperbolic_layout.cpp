#include "erlangen/layout/hyperbolic_layout.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/hyperbolic/poincare.hpp"
#include "erlangen/mesh/surgery.hpp"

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


namespace {

// The developing map multiplies a frame by a translation and a rotation per face crossed, with
// frames of norm up to cosh^2 of the distance from the root face: in double precision the
// rounding of these products, not the metric, limited the layout (relative edge errors ~4e-11
// and relation residuals ~1e-9 on a 20k-face genus-2 domain), and in long double it still did
// at genus >= 5 (domains reaching 18-26 from their centre). The frames are therefore developed
// in quadruple precision (quad_precision.hpp) and the positions rounded once.
using Frame = QuadFrame;
using Point3 = QuadPoint;

// cosh from sinh in quadruple precision, so that c^2 - s^2 = 1 holds to quadruple precision: a
// long double pair misses it by 1e-19, and frames that leave SO+(2,1) by that much per face
// drift off the group by ~1e-19 e^(2d) (points left the hyperboloid by 1e-10 at genus 3).
Frame translation_x(long double d) {
  const Quad s = std::sinh(d), c = quad_sqrt(1 + s * s);
  Frame m;
  m << c, 0, s, 0, 1, 0, s, 0, c;
  return m;
}

Frame rotation(long double theta) {
  Quad c = std::cos(theta), s = std::sin(theta);
  const Quad r = quad_sqrt(c * c + s * s);  // c^2 + s^2 = 1 to quadruple precision, as above
  c /= r, s /= r;
  Frame m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Quad minkowski(const Point3& a, const Point3& b) { return a.x() * b.x() + a.y() * b.y() - a.z() * b.z(); }

}  // namespace

HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length) {
  HyperbolicLayout layout;
  const Index V = disk.vertex_count();
  std::vector<Point3> position(V, Point3::Zero());
  std::vector<char> placed(V, 0);

  const Index root = central_face(disk);

  // Frames: F(next h) = F(h) T(l_h) R(pi - angle at head(h)) within a face, and across an edge
  // F(twin h) = F(h) T(l_h) R(pi).
  const long double pi = std::numbers::pi_v<long double>;
  std::vector<Frame> frame(disk.halfedge_count(), Frame::Zero());
  auto set_face_frames = [&](Index h, const Frame& frame_h) {
    const Index hn = disk.next(h), hp = disk.prev(h);
    const double la = length(h), lb = length(hn), lc = length(hp);
    // Angles at head(h) (opposite prev(h)) and at head(next h) (opposite h).
    const double at_b = corner_angle_from_lengths(lc, la, lb, Background::Hyperbolic);
    const double at_c = corner_angle_from_lengths(la, lb, lc, Background::Hyperbolic);
    frame[h] = frame_h;
    frame[hn] = frame_h * translation_x(la) * rotation(pi - at_b);
    frame[hp] = frame[hn] * translation_x(lb) * rotation(pi - at_c);
    for (Index g : {h, hn, hp}) {
      const Index v = disk.tail(g);
      if (placed[v]) continue;
      position[v] = frame[g].col(2);
      placed[v] = 1;
    }
  };
  std::vector<char> done(disk.face_count(), 0);
  std::queue<Index> queue;
  done[root] = 1;
  set_face_frames(disk.face_halfedge(root), Frame::Identity());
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
      set_face_frames(t, frame[h] * translation_x(length(h)) * rotation(pi));
      queue.push(g);
    }
  }

  // Re-centre: the boost taking the normalized centre of mass to (0, 0, 1).
  Point3 centre = Point3::Zero();
  for (const auto& p : position) centre += p;
  centre /= quad_sqrt(-minkowski(centre, centre));
  const Point3 origin(0, 0, 1);
  if ((centre - origin).squaredNorm() > Quad(1e-24)) {
    // Frame at the centre pointing away from the origin, mapped to the frame at the origin
    // pointing in the same spatial direction, then continued: a pure boost.
    const Quad s = quad_sqrt(centre.x() * centre.x() + centre.y() * centre.y());
    const Point3 towards(centre.x() / s, centre.y() / s, 0);
    Frame from;
    from.col(0) = Point3(towards.x() * centre.z(), towards.y() * centre.z(), s);  // tangent at centre
    from.col(1) = Point3(-towards.y(), towards.x(), 0);
    from.col(2) = centre;
    Frame to;
    to.col(0) = Point3(towards.x(), towards.y(), 0);
    to.col(1) = Point3(-towards.y(), towards.x(), 0);
    to.col(2) = origin;
    const Frame J = Point3(1, 1, -1).asDiagonal();
    const Frame boost = to * (J * from.transpose() * J);
    for (auto& p : position) p = boost * p;
    for (auto& f : frame)
      if (f(2, 2) != 0) f = boost * f;
  }
  layout.hyperboloid.resize(V);
  for (Index v = 0; v < V; ++v) layout.hyperboloid[v] = position[v].cast<double>();
  layout.halfedge_frame = std::move(frame);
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
