#include "erlangen/topology/refined_metric.hpp"

#include "erlangen/geometry/quad_triangle_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"

#include <quadmath.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace erlangen {

namespace {

// The few functions refined_lengths needs, in double and in quadruple precision.
double sqrt_of(double x) { return std::sqrt(x); }
double asinh_of(double x) { return std::asinh(x); }
Quad sqrt_of(Quad x) { return sqrtq(x); }
Quad asinh_of(Quad x) { return asinhq(x); }

// The input face's corners on the hyperboloid: corner 0 at (0, 0, 1), corner 1 on the x axis.
template <typename Point>
std::array<Point, 3> input_face_corners(double a, double b, double c) {
  const double alpha = corner_angle_from_lengths(b, c, a, Background::Hyperbolic);  // at corner 0
  return {Point(0, 0, 1), Point(std::sinh(a), 0, std::cosh(a)),
          Point(std::sinh(c) * std::cos(alpha), std::sinh(c) * std::sin(alpha), std::cosh(c))};
}
template <typename Point>
std::array<Point, 3> input_face_corners(Quad a, Quad b, Quad c) {
  const QuadCorner alpha = hyperbolic_corner(b, c, a, false);
  return {Point(0, 0, 1), Point(sinhq(a), 0, coshq(a)), Point(sinhq(c) * alpha.cos, sinhq(c) * alpha.sin, coshq(c))};
}

// Every refined edge measured inside its input face. Flat: the face in the plane z = 0, points
// by barycentric coordinates, Euclidean distance. Hyperbolic: the face on the hyperboloid
// (corner 0 at (0, 0, 1)), points by the same barycentric coordinates of the hyperboloid vectors,
// normalized: the Klein model's projective map, which takes straight segments of the input's
// Euclidean triangle to geodesic segments, so the refined triangles tile the hyperbolic one
// exactly and an edge point depends only on its input edge (both faces agree).
template <typename Real>
EdgeData<Real> refined_lengths(const RefinedMesh& refined, const HalfedgeMesh& input, const EdgeData<Real>& lengths,
                               Background background) {
  using Point = Eigen::Matrix<Real, 3, 1>;
  const bool hyperbolic = background == Background::Hyperbolic;
  const HalfedgeMesh& mesh = refined.mesh;
  EdgeData<Real> result(mesh, Real(-1));
  auto normalized = [&](const Point& p) -> Point {
    if (!hyperbolic) return p;
    return p / sqrt_of(p.z() * p.z() - p.x() * p.x() - p.y() * p.y());
  };
  auto distance = [&](const Point& p, const Point& q) -> Real {
    const Point d = p - q;
    if (!hyperbolic) return sqrt_of(d.squaredNorm());
    // 2 asinh(|p - q|_M / 2): no cancellation for short edges (the Minkowski square of a chord
    // between points of the hyperboloid is positive).
    return 2 * asinh_of(sqrt_of(std::max(Real(0), d.x() * d.x() + d.y() * d.y() - d.z() * d.z())) / 2);
  };
  for (Index f = 0; f < mesh.face_count(); ++f) {
    // The input face: corner 0 at the origin, corner 1 on the x axis, corner 2 above it.
    const Index F = refined.input_face[f];
    const Index h0 = input.face_halfedge(F), h1 = input.next(h0), h2 = input.next(h1);
    const Real a = lengths[HalfedgeMesh::edge(h0)], b = lengths[HalfedgeMesh::edge(h1)],
               c = lengths[HalfedgeMesh::edge(h2)];
    std::array<Point, 3> corner;
    if (hyperbolic) {
      corner = input_face_corners<Point>(a, b, c);
    } else {
      const Real x = (a * a + c * c - b * b) / (2 * a);
      corner = {Point(0, 0, 0), Point(a, 0, 0), Point(x, sqrt_of(std::max(Real(0), c * c - x * x)), 0)};
    }
    const Triangle corners = input.face_vertices(F);
    auto corner_of = [&](Index v) -> int {
      for (int k = 0; k < 3; ++k)
        if (corners[k] == v) return k;
      throw std::logic_error("refined metric: a refined vertex does not lie on its input face");
    };
    auto place = [&](Index v) -> Point {
      const SurfacePoint& p = refined.input_point[v];
      if (p.input_vertex != kInvalidIndex) return corner[corner_of(p.input_vertex)];
      if (p.input_halfedge != kInvalidIndex) {
        const Point& from = corner[corner_of(input.tail(p.input_halfedge))];
        const Point& to = corner[corner_of(input.head(p.input_halfedge))];
        return normalized(from + Real(p.t) * (to - from));
      }
      if (p.face != F) throw std::logic_error("refined metric: a refined vertex does not lie on its input face");
      return normalized(Real(p.bary[0]) * corner[0] + Real(p.bary[1]) * corner[1] + Real(p.bary[2]) * corner[2]);
    };
    Index h = mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
      const Index e = HalfedgeMesh::edge(h);
      if (result[e] < 0) result[e] = distance(place(mesh.head(h)), place(mesh.tail(h)));
    }
  }
  return result;
}

}  // namespace

EdgeData<double> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                      const EdgeData<double>& lengths) {
  return refined_lengths(refined, input, lengths, Background::Euclidean);
}

EdgeData<Quad> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                    const EdgeData<Quad>& lengths) {
  return refined_lengths(refined, input, lengths, Background::Euclidean);
}

EdgeData<double> refined_hyperbolic_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                            const EdgeData<double>& lengths) {
  return refined_lengths(refined, input, lengths, Background::Hyperbolic);
}

EdgeData<Quad> refined_hyperbolic_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                          const EdgeData<Quad>& lengths) {
  return refined_lengths(refined, input, lengths, Background::Hyperbolic);
}

}  // namespace erlangen
