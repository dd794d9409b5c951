#include "erlangen/topology/refined_metric.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {

EdgeData<double> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input, const EdgeData<double>& lengths) {
  const HalfedgeMesh& mesh = refined.mesh;
  EdgeData<double> result(mesh, -1.0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    // The input face in the plane: corner 0 at the origin, corner 1 on the x axis.
    const Index F = refined.input_face[f];
    const Index h0 = input.face_halfedge(F), h1 = input.next(h0), h2 = input.next(h1);
    const double a = lengths[HalfedgeMesh::edge(h0)], b = lengths[HalfedgeMesh::edge(h1)], c = lengths[HalfedgeMesh::edge(h2)];
    const double x = (a * a + c * c - b * b) / (2 * a);
    const Eigen::Vector2d corner[3] = {{0, 0}, {a, 0}, {x, std::sqrt(std::max(0.0, c * c - x * x))}};
    const Triangle corners = input.face_vertices(F);
    auto corner_of = [&](Index v) -> int {
      for (int k = 0; k < 3; ++k)
        if (corners[k] == v) return k;
      throw std::logic_error("refined_flat_lengths: a refined vertex does not lie on its input face");
    };
    auto place = [&](Index v) -> Eigen::Vector2d {
      const SurfacePoint& p = refined.input_point[v];
      if (p.input_vertex != kInvalidIndex) return corner[corner_of(p.input_vertex)];
      if (p.input_halfedge != kInvalidIndex) {
        const Eigen::Vector2d& from = corner[corner_of(input.tail(p.input_halfedge))];
        const Eigen::Vector2d& to = corner[corner_of(input.head(p.input_halfedge))];
        return from + p.t * (to - from);
      }
      if (p.face != F) throw std::logic_error("refined_flat_lengths: a refined vertex does not lie on its input face");
      return p.bary[0] * corner[0] + p.bary[1] * corner[1] + p.bary[2] * corner[2];
    };
    Index h = mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
      const Index e = HalfedgeMesh::edge(h);
      if (result[e] < 0) result[e] = (place(mesh.head(h)) - place(mesh.tail(h))).norm();
    }
  }
  return result;
}

}  // namespace erlangen
