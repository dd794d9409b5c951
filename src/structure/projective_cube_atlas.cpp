#include "erlangen/structure/projective_cube_atlas.hpp"

#include "erlangen/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace erlangen {

Eigen::Vector2d chart_coordinates(const CubeChart& chart, const Vec3& p) {
  const Vec3 q = chart.projection * p;
  return Eigen::Vector2d(q.x() / q.z(), q.y() / q.z());
}

namespace {

std::array<CubeChart, 6> cube_charts() {
  std::array<CubeChart, 6> charts;
  const char* names[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int k = 0; k < 6; ++k) {
    const int a = k / 2;
    const double s = k % 2 == 0 ? 1.0 : -1.0;
    Vec3 e = Vec3::Zero(), t1 = Vec3::Zero(), t2 = Vec3::Zero();
    e[a] = s;
    t1[(a + 1) % 3] = 1;
    t2[(a + 2) % 3] = s;  // t1 x t2 = e for both signs
    charts[k].name = names[k];
    charts[k].axis = e;
    charts[k].projection.row(0) = t1.transpose();
    charts[k].projection.row(1) = t2.transpose();
    charts[k].projection.row(2) = e.transpose();
  }
  return charts;
}

}  // namespace

ProjectiveCubeAtlas projective_cube_atlas(const HalfedgeMesh& mesh, const std::vector<Vec3>& x) {
  ProjectiveCubeAtlas atlas;
  atlas.charts = cube_charts();
  atlas.face_chart = FaceData<int>(mesh, -1);
  // Per vertex, a bit per chart that covers it.
  std::vector<unsigned char> vertex_charts(mesh.vertex_count(), 0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    int best = -1;
    double best_depth = 0;
    for (int k = 0; k < 6; ++k) {
      double depth = std::numeric_limits<double>::infinity();
      for (Index v : t) depth = std::min(depth, atlas.charts[k].axis.dot(x[v]));
      if (depth > best_depth) best = k, best_depth = depth;
    }
    if (best < 0)
      throw GeometryError(
          "face " + std::to_string(f) +
          " of the spherical image lies in no open hemisphere of the six cube charts (too large a face)");
    CubeChart& chart = atlas.charts[best];
    atlas.face_chart[f] = best;
    chart.faces.push_back(f);
    const Eigen::Vector2d a = chart_coordinates(chart, x[t[0]]), b = chart_coordinates(chart, x[t[1]]),
                          c = chart_coordinates(chart, x[t[2]]);
    const Eigen::Vector2d ab = b - a, ac = c - a;
    if (ab.x() * ac.y() - ab.y() * ac.x() <= 0) ++chart.flipped_faces;
    for (Index v : t) vertex_charts[v] |= (unsigned char)(1u << best);
  }
  for (int k = 0; k < 6; ++k)
    for (Index v = 0; v < mesh.vertex_count(); ++v) atlas.charts[k].vertex_count += (vertex_charts[v] >> k) & 1u;

  for (int j = 0; j < 6; ++j)
    for (int k = j + 1; k < 6; ++k) {
      ChartTransition transition;
      transition.from = j;
      transition.to = k;
      transition.matrix = atlas.charts[k].projection * atlas.charts[j].projection.transpose();
      for (Index v = 0; v < mesh.vertex_count(); ++v) {
        if (((vertex_charts[v] >> j) & 1u) == 0 || ((vertex_charts[v] >> k) & 1u) == 0) continue;
        ++transition.shared_vertices;
        const Eigen::Vector2d from = chart_coordinates(atlas.charts[j], x[v]);
        const Eigen::Vector2d to = chart_coordinates(atlas.charts[k], x[v]);
        const Vec3 image = transition.matrix * Vec3(from.x(), from.y(), 1);
        const Eigen::Vector2d mapped(image.x() / image.z(), image.y() / image.z());
        transition.max_residual = std::max(transition.max_residual, (mapped - to).norm() / std::max(1.0, to.norm()));
      }
      if (transition.shared_vertices == 0) continue;
      atlas.max_transition_residual = std::max(atlas.max_transition_residual, transition.max_residual);
      atlas.transitions.push_back(transition);
    }
  return atlas;
}

}  // namespace erlangen
