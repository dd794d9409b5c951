#include "erlangen/layout/hyperbolic_layout.hpp"

#include "erlangen/geometry/quad_triangle_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/hyperbolic/poincare.hpp"
#include "erlangen/layout/face_walk.hpp"
#include "erlangen/mesh/surgery.hpp"

#include <Eigen/Geometry>
#include <quadmath.h>

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <limits>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace erlangen {

double minkowski_dot(const HyperboloidPoint& a, const HyperboloidPoint& b) {
  return a.x() * b.x() + a.y() * b.y() - a.z() * b.z();
}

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
// frames of norm up to cosh^2 of the distance from the root face: the rounding of these
// products, eps e^(2 reach), not the metric, limits the layout in double precision already at
// genus 2, and in long double from genus 4 on, whose domains reach far from their centre. The
// frames are developed in x87 long double first and again in quadruple precision (core/quad.hpp,
// an order of magnitude slower) when the domain reaches beyond kLongDoubleReach, where long
// double keeps less than ~1e-14.
constexpr long double kLongDoubleReach = 6;

long double root(long double x) { return std::sqrt(x); }
Quad root(Quad x) { return quad_sqrt(x); }

// Rotation by pi - theta, the turn at a corner of angle theta.
QuadFrame turn(const QuadCorner& corner) {
  const Quad r = quad_sqrt(corner.cos * corner.cos + corner.sin * corner.sin);
  const Quad c = -corner.cos / r, s = corner.sin / r;
  QuadFrame m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

// The steps of the developing map along a halfedge h of a face: the translation by its length,
// and the turn at head(h) (rotation by pi minus the angle opposite prev(h)).
template <typename Real>
struct DoubleLengthSteps {
  const HalfedgeMesh& disk;
  const std::function<double(Index)>& length;
  Eigen::Matrix<Real, 3, 3> translation(Index h) const { return lorentz_translation_x<Real>(length(h)); }
  // Rotation by pi - theta for the corner theta at head(h), opposite prev(h).
  Eigen::Matrix<Real, 3, 3> turn(Index h) const {
    const ExtendedCorner corner = hyperbolic_corner_cos_sin(length(disk.prev(h)), length(h), length(disk.next(h)));
    Real c = -corner.cos, s = corner.sin;
    const Real r = root(c * c + s * s);  // c^2 + s^2 = 1 in the working precision, as rotation()
    c /= r, s /= r;
    Eigen::Matrix<Real, 3, 3> m;
    m << c, -s, 0, s, c, 0, 0, 0, 1;
    return m;
  }
};

// Quadruple-precision lengths: the translation by sinhq (lorentz_translation_x) and the turn from
// the corner's cosine and sine (quad_triangle_geometry.hpp), so that nothing is rounded to long
// double.
struct QuadLengthSteps {
  const HalfedgeMesh& disk;
  const std::vector<Quad>& length;
  QuadFrame translation(Index h) const { return lorentz_translation_x(length[std::size_t(h)]); }
  QuadFrame turn(Index h) const {
    return erlangen::turn(hyperbolic_corner(length[std::size_t(disk.prev(h))], length[std::size_t(h)],
                                            length[std::size_t(disk.next(h))], false));
  }
};

// One array holds the development and the result: frames computed in `Real` are kept in the
// storage of the quadruple-precision frames returned (a long double takes 16 bytes as a Quad
// does), and recentred() turns each into its quad value in place. A second array would be as
// many fresh pages, which the kernel zeroes, and storing quad values during the development
// instead costs two software conversions per entry.
template <typename Real>
Eigen::Matrix<Real, 3, 3> load_frame(const QuadFrame& slot) {
  static_assert(sizeof(Real) == sizeof(Quad));
  Eigen::Matrix<Real, 3, 3> f;
  std::memcpy(f.data(), slot.data(), sizeof(Real) * 9);
  return f;
}

template <typename Real>
void store_frame(QuadFrame& slot, const Eigen::Matrix<Real, 3, 3>& f) {
  static_assert(sizeof(Real) == sizeof(Quad));
  std::memcpy(slot.data(), f.data(), sizeof(Real) * 9);
}

// Frames of every interior halfedge, breadth first from `root_face`: F(next h) = F(h) T(l_h)
// R(pi - angle at head(h)) within a face, and across an edge F(twin h) = F(h) T(l_h) R(pi).
// Boundary halfedges keep the zero matrix (zero bytes in either precision). Stored in `Real`
// (load_frame); recentred() makes them quad.
template <typename Real, typename Steps>
std::vector<QuadFrame> develop(const HalfedgeMesh& disk, const Steps& steps, Index root_face) {
  using Frame = Eigen::Matrix<Real, 3, 3>;
  // Uninitialised (Eigen's fixed-size default): every interior halfedge is set below.
  std::vector<QuadFrame> frame(std::size_t(disk.halfedge_count()));
  for (Index h = 0; h < disk.halfedge_count(); ++h)
    if (disk.is_boundary_halfedge(h)) frame[std::size_t(h)].setZero();
  auto set_face_frames = [&](Index h, const Frame& frame_h) {
    const Index hn = disk.next(h), hp = disk.prev(h);
    const Frame frame_hn = frame_h * steps.translation(h) * steps.turn(h);
    store_frame(frame[std::size_t(h)], frame_h);
    store_frame(frame[std::size_t(hn)], frame_hn);
    store_frame<Real>(frame[std::size_t(hp)], frame_hn * steps.translation(hn) * steps.turn(hn));
  };
  Frame half_turn;  // rotation by pi
  half_turn << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  set_face_frames(disk.face_halfedge(root_face), Frame::Identity());
  Index reached = 1;
  for_each_face_breadth_first(disk, root_face, [&](Index h, Index t) {
    set_face_frames(t, load_frame<Real>(frame[std::size_t(h)]) * steps.translation(h) * half_turn);
    ++reached;
  });
  // The frames of faces not reached would be uninitialised.
  if (reached != disk.face_count()) throw std::invalid_argument("layout_hyperbolic_disk: the disk is not connected");
  return frame;
}

// Moves the developed frames (in `Real`, see load_frame) so that the vertices' normalized centre
// of mass is the origin (a pure boost) and makes them quad, in place; the positions in double.
template <typename Real>
std::vector<QuadFrame> recentred(const HalfedgeMesh& disk, std::vector<QuadFrame> frame,
                                 std::vector<HyperboloidPoint>& positions) {
  using Frame = Eigen::Matrix<Real, 3, 3>;
  using Point = Eigen::Matrix<Real, 3, 1>;
  // For the centre of mass, any frame of a halfedge leaving the vertex will do.
  std::vector<Point> position(std::size_t(disk.vertex_count()), Point::Zero());
  for (Index h = 0; h < disk.halfedge_count(); ++h)
    if (!disk.is_boundary_halfedge(h))
      position[std::size_t(disk.tail(h))] = load_frame<Real>(frame[std::size_t(h)]).col(2);
  Point centre = Point::Zero();
  for (const Point& p : position) centre += p;
  centre /= root(centre.z() * centre.z() - centre.x() * centre.x() - centre.y() * centre.y());
  const Point origin(0, 0, 1);
  Frame boost = Frame::Identity();
  const bool boosted = (centre - origin).squaredNorm() > Real(1e-24);
  if (boosted) {
    // Frame at the centre pointing away from the origin, mapped to the frame at the origin
    // pointing in the same spatial direction, then continued: a pure boost.
    const Real s = root(centre.x() * centre.x() + centre.y() * centre.y());
    const Point towards(centre.x() / s, centre.y() / s, 0);
    Frame from;
    from.col(0) = Point(towards.x() * centre.z(), towards.y() * centre.z(), s);  // tangent at centre
    from.col(1) = Point(-towards.y(), towards.x(), 0);
    from.col(2) = centre;
    Frame to;
    to.col(0) = Point(towards.x(), towards.y(), 0);
    to.col(1) = Point(-towards.y(), towards.x(), 0);
    to.col(2) = origin;
    const Frame J = Point(1, 1, -1).asDiagonal();
    boost = to * (J * from.transpose() * J);
  }
  for (QuadFrame& f : frame) {
    const Frame developed = load_frame<Real>(f);
    if (developed(2, 2) == 0) continue;  // a boundary halfedge's zero frame
    const Frame moved = boosted ? Frame(boost * developed) : developed;
    // Developed many faces deep in long double, the frames leave SO+(2,1) by |F^T J F - J| ~
    // eps e^(2d) times the depth, and every consumer inverts them as J F^T J (lorentz_inverse),
    // exact only on the group; projected here they keep eps e^(2d), their vertices (column 2)
    // keeping their rays to rounding. Quad developments are left as they are: their eps is 1e15
    // times smaller.
    // Beyond long double's reach, in the first pass of a domain then developed again in quad, a
    // frame can be too far off the group to project (a column no longer time- or spacelike, whose
    // root would be NaN); it only places the centre.
    if constexpr (std::is_same_v<Real, long double>) {
      const Real norm =
          moved(2, 2) * moved(2, 2) - moved(0, 2) * moved(0, 2) - moved(1, 2) * moved(1, 2);  // 1 on the group
      if (std::abs(norm - 1) < Real(1e-6)) {
        f = lorentz_projected(moved).template cast<Quad>();
        continue;
      }
    }
    f = moved.template cast<Quad>();
  }
  positions.clear();
  for (const QuadPoint& p : vertex_positions(disk, frame)) positions.push_back(p.cast<double>());
  return frame;
}

}  // namespace

std::vector<QuadPoint> vertex_positions(const HalfedgeMesh& disk, const std::vector<QuadFrame>& halfedge_frame) {
  std::vector<QuadPoint> position(std::size_t(disk.vertex_count()), QuadPoint(0, 0, 1));
  for (Index h = 0; h < disk.halfedge_count(); ++h)
    if (!disk.is_boundary_halfedge(h)) position[std::size_t(disk.tail(h))] = halfedge_frame[std::size_t(h)].col(2);
  for (Index h = 0; h < disk.halfedge_count(); ++h)  // along the boundary: these win
    if (!disk.is_boundary_halfedge(h) && disk.is_boundary_halfedge(HalfedgeMesh::twin(h)))
      position[std::size_t(disk.tail(h))] = halfedge_frame[std::size_t(h)].col(2);
  return position;
}

namespace {

// Positions, Poincaré coordinates and the edge-length check of a layout whose frames are set.
void finish_layout(const HalfedgeMesh& disk, const std::function<double(Index)>& length, HyperbolicLayout& layout) {
  const Index V = disk.vertex_count();
  layout.poincare.resize(V);
  for (Index v = 0; v < V; ++v) layout.poincare[v] = hyperboloid_to_poincare(layout.hyperboloid[v]);
  for (Index e = 0; e < disk.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double l = length(disk.is_boundary_halfedge(h) ? HalfedgeMesh::twin(h) : h);
    const double d = hyperbolic_distance(layout.hyperboloid[disk.tail(h)], layout.hyperboloid[disk.head(h)]);
    layout.max_relative_edge_error = std::max(layout.max_relative_edge_error, std::abs(d - l) / l);
  }
}

// The face closest to the origin of a recentred layout (smallest sum of its corners' t): the root
// for developing again. Precision goes with the reach from the root, eps e^(2 reach), and
// central_face() (combinatorial) can sit far off the centre of mass of a far-reaching domain,
// where developing from it costs digits even in quadruple precision.
Index face_nearest_origin(const HalfedgeMesh& disk, const std::vector<HyperboloidPoint>& position) {
  Index best = 0;
  double best_t = std::numeric_limits<double>::infinity();
  for (Index f = 0; f < disk.face_count(); ++f) {
    const Triangle t = disk.face_vertices(f);
    const double sum =
        position[std::size_t(t[0])].z() + position[std::size_t(t[1])].z() + position[std::size_t(t[2])].z();
    if (sum < best_t) best_t = sum, best = f;
  }
  return best;
}

}  // namespace

HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length) {
  HyperbolicLayout layout;
  const Index root_face = central_face(disk);
  const DoubleLengthSteps<long double> long_double_steps{disk, length};
  layout.halfedge_frame =
      recentred<long double>(disk, develop<long double>(disk, long_double_steps, root_face), layout.hyperboloid);
  // The reach that matters is the one from the centre of mass (the root face can sit off-centre,
  // and software quad arithmetic costs well over an order of magnitude more).
  double far = 1;  // the largest t: cosh of the reach from the centre
  for (const HyperboloidPoint& p : layout.hyperboloid) far = std::max(far, p.z());
  if (std::acosh(far) > double(kLongDoubleReach)) {
    const DoubleLengthSteps<Quad> quad_steps{disk, length};
    layout.halfedge_frame = std::vector<QuadFrame>();  // freed before the second development
    layout.halfedge_frame = recentred<Quad>(
        disk, develop<Quad>(disk, quad_steps, face_nearest_origin(disk, layout.hyperboloid)), layout.hyperboloid);
  }
  finish_layout(disk, length, layout);
  return layout;
}

HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::vector<Quad>& halfedge_length) {
  HyperbolicLayout layout;
  const std::function<double(Index)> rounded = [&](Index h) { return double(halfedge_length[std::size_t(h)]); };
  // A first development in long double finds the centre, from which the quadruple one starts.
  const DoubleLengthSteps<long double> long_double_steps{disk, rounded};
  recentred<long double>(disk, develop<long double>(disk, long_double_steps, central_face(disk)), layout.hyperboloid);
  const QuadLengthSteps steps{disk, halfedge_length};
  layout.halfedge_frame = recentred<Quad>(
      disk, develop<Quad>(disk, steps, face_nearest_origin(disk, layout.hyperboloid)), layout.hyperboloid);
  finish_layout(disk, rounded, layout);
  return layout;
}

}  // namespace erlangen
