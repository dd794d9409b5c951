#include "erlangen/flow/straightened_metric.hpp"

#include "erlangen/core/stopwatch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

StraightenedMetric straighten_input_edges(const HalfedgeMesh& input, const HalfedgeMesh& triangulation,
                                          const EdgeData<double>& lengths, Background background,
                                          const std::vector<EdgeFlip>& flips, double curvature_tolerance) {
  StraightenedMetric result;
  result.flips = Index(flips.size());
  Stopwatch clock;
  const EdgePaths paths = track_edge_paths(input.edge_count(), flips);
  result.tracking_seconds = clock.seconds();

  clock.restart();
  result.lengths = EdgeData<double>(input);
  const Index edges = input.edge_count();
#pragma omp parallel for schedule(dynamic, 256)
  for (Index e = 0; e < edges; ++e)
    result.lengths[e] = developed_path_length(triangulation, lengths, paths.halfedges[std::size_t(e)], background);
  for (Index e = 0; e < edges; ++e) {
    const auto& path = paths.halfedges[std::size_t(e)];
    result.longest_path = std::max(result.longest_path, Index(path.size()));
    result.moved_edges += path.size() != 1 || path[0] != HalfedgeMesh::edge_halfedge(e);
  }

  // An input face (a, b, c) folds over when its geodesic triangle is negatively oriented: develop
  // the path a -> b -> c (the two tracked paths joined at b) and look at the turn at a, in the
  // Klein model for a hyperbolic metric (it keeps straight lines and orientation).
  // An input face whose three edges never moved and follow each other in the triangulation too is
  // one of its faces, a triangle of the metric, positively oriented: nothing to develop (most
  // faces: flips are few next to them).
  std::vector<char> folded(std::size_t(input.face_count()), 0);
  auto unmoved = [&](Index h) {
    const std::vector<Index>& path = paths.halfedges[std::size_t(HalfedgeMesh::edge(h))];
    return path.size() == 1 && path[0] == HalfedgeMesh::edge_halfedge(HalfedgeMesh::edge(h));
  };
#pragma omp parallel for schedule(dynamic, 256)
  for (Index f = 0; f < input.face_count(); ++f) {
    const Index h0 = input.face_halfedge(f), h1 = input.next(h0);
    const Index h2 = input.next(h1);
    if (unmoved(h0) && unmoved(h1) && unmoved(h2) && triangulation.next(h0) == h1 && triangulation.next(h1) == h2)
      continue;
    auto path_of = [&](Index h) -> std::vector<Index> {
      std::vector<Index> p = paths.halfedges[std::size_t(HalfedgeMesh::edge(h))];
      if (h % 2 == 1) {  // the path runs along 2e: reverse it
        std::reverse(p.begin(), p.end());
        for (Index& g : p) g = HalfedgeMesh::twin(g);
      }
      return p;
    };
    std::vector<Index> abc = path_of(h0);
    const std::size_t at_b = abc.size();
    const std::vector<Index> bc = path_of(h1);
    abc.insert(abc.end(), bc.begin(), bc.end());
    const std::vector<Eigen::Vector3d> points = developed_path(triangulation, lengths, abc, background);
    const Eigen::Vector3d& b = points[at_b];
    const Eigen::Vector3d& c = points.back();
    folded[std::size_t(f)] = !(b.x() * c.y() - b.y() * c.x() > 0);  // (x, y) / t has the same sign
  }

  VertexData<double> angle_sum(input, 0.0);
  for (Index f = 0; f < input.face_count(); ++f) {
    const Index h0 = input.face_halfedge(f), h1 = input.next(h0), h2 = input.next(h1);
    const double a = result.lengths[HalfedgeMesh::edge(h1)], b = result.lengths[HalfedgeMesh::edge(h2)],
                 c = result.lengths[HalfedgeMesh::edge(h0)];
    if (folded[std::size_t(f)] || !satisfies_triangle_inequality(a, b, c, background)) {
      result.invalid_faces.push_back(f);
      continue;
    }
    const auto angles = corner_angles_from_lengths(a, b, c, background);  // at tail(h0), tail(h1), tail(h2)
    angle_sum[input.tail(h0)] += angles[0], angle_sum[input.tail(h1)] += angles[1],
        angle_sum[input.tail(h2)] += angles[2];
    result.area += triangle_area_from_lengths(a, b, c, background);
  }
  for (Index v = 0; v < input.vertex_count(); ++v) {
    const double full = input.is_boundary_vertex(v) ? std::numbers::pi : 2 * std::numbers::pi;
    result.max_curvature_error = std::max(result.max_curvature_error, std::abs(full - angle_sum[v]));
  }
  result.straightening_seconds = clock.seconds();

  if (!result.invalid_faces.empty()) {
    result.reason = std::to_string(result.invalid_faces.size()) + " input faces (the first " +
                    std::to_string(result.invalid_faces.front()) +
                    ") fold over or violate the triangle inequality with the straightened edges: the input's faces "
                    "are not straight in the final metric (only the common refinement with the final triangulation "
                    "describes them: common_refinement.hpp)";
  } else if (!(result.max_curvature_error <= curvature_tolerance * 2 * std::numbers::pi)) {
    result.reason = "the straightened input has an angle-sum defect of " + std::to_string(result.max_curvature_error) +
                    " rad: it is no geodesic triangulation of the final metric (only the common refinement with the "
                    "final triangulation describes it: common_refinement.hpp)";
  } else {
    result.valid = true;
  }
  return result;
}

Outcome StraightenedMetric::outcome() const {
  return valid ? Outcome::success() : Outcome::failure(Status::Failed, reason);
}

}  // namespace erlangen
