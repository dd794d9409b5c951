#include "erlangen/flow/edge_paths.hpp"

#include "erlangen/layout/hyperbolic_layout.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace erlangen {

EdgePaths track_edge_paths(Index edge_count, const std::vector<EdgeFlip>& flips) {
  EdgePaths paths;
  paths.halfedges.resize(std::size_t(edge_count));
  // through[e]: the paths that used edge e when they were last rewritten (entries go stale when a
  // cancellation removes e; a path without e is left unchanged, so stale entries are harmless).
  std::vector<std::vector<Index>> through(static_cast<std::size_t>(edge_count));
  for (Index e = 0; e < edge_count; ++e) {
    paths.halfedges[std::size_t(e)] = {HalfedgeMesh::edge_halfedge(e)};
    through[std::size_t(e)] = {e};
  }
  std::vector<Index> rewritten;
  for (const EdgeFlip& flip : flips) {
    const Index h = HalfedgeMesh::edge_halfedge(flip.edge), t = HalfedgeMesh::twin(h);
    // h = a -> b becomes a -> c -> b (twin(prev), twin(next)); t = b -> a becomes next, prev.
    const Index ac = HalfedgeMesh::twin(flip.prev), cb = HalfedgeMesh::twin(flip.next);
    std::vector<Index> users = std::move(through[std::size_t(flip.edge)]);
    through[std::size_t(flip.edge)].clear();
    std::sort(users.begin(), users.end());
    users.erase(std::unique(users.begin(), users.end()), users.end());
    for (Index p : users) {
      std::vector<Index>& path = paths.halfedges[std::size_t(p)];
      rewritten.clear();
      bool changed = false;
      auto append = [&rewritten](Index g) {
        if (!rewritten.empty() && rewritten.back() == HalfedgeMesh::twin(g)) rewritten.pop_back();
        else rewritten.push_back(g);
      };
      for (Index g : path) {
        if (g == h) append(ac), append(cb), changed = true;
        else if (g == t) append(flip.next), append(flip.prev), changed = true;
        else append(g);
      }
      if (!changed) continue;
      path = rewritten;
      for (Index g : {flip.next, flip.prev}) through[std::size_t(HalfedgeMesh::edge(g))].push_back(p);
    }
  }
  return paths;
}

namespace {

// The corner of face(g) at tail(g): between g and next_outgoing(g).
double corner_at_tail(const HalfedgeMesh& m, const EdgeData<double>& l, Index g, Background background) {
  return corner_angle_from_lengths(l[HalfedgeMesh::edge(m.next(g))], l[HalfedgeMesh::edge(g)],
                                   l[HalfedgeMesh::edge(m.prev(g))], background);
}

// The angle from `from` counter-clockwise to `to`, two halfedges leaving one vertex.
double turning_angle(const HalfedgeMesh& m, const EdgeData<double>& l, Index from, Index to, Background background) {
  double angle = 0;
  for (Index g = from; g != to; g = m.next_outgoing(g)) angle += corner_at_tail(m, l, g, background);
  return angle;
}

}  // namespace

std::vector<Eigen::Vector3d> developed_path(const HalfedgeMesh& m, const EdgeData<double>& l,
                                            const std::vector<Index>& path, Background background) {
  // Each halfedge's frame (tail at the origin, head on the positive x axis, face on the left)
  // follows from the previous one's by a translation along it and a rotation by pi plus the
  // turning angle, both computed at the origin, as hyperbolic_layout.hpp builds its frames.
  std::vector<Eigen::Vector3d> points;
  points.reserve(path.size() + 1);
  if (background == Background::Euclidean) {
    std::complex<double> position = 0, direction = 1;
    points.emplace_back(0, 0, 1);
    for (std::size_t k = 0; k < path.size(); ++k) {
      position += l[HalfedgeMesh::edge(path[k])] * direction;
      points.emplace_back(position.real(), position.imag(), 1);
      if (k + 1 < path.size())
        direction *= -std::polar(1.0, turning_angle(m, l, HalfedgeMesh::twin(path[k]), path[k + 1], background));
    }
    return points;
  }
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  points.emplace_back(0, 0, 1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double length = l[HalfedgeMesh::edge(path[k])];
    points.push_back(frame * Eigen::Vector3d(std::sinh(length), 0, std::cosh(length)));
    if (k + 1 < path.size()) {
      const double turn = turning_angle(m, l, HalfedgeMesh::twin(path[k]), path[k + 1], background);
      frame = frame * lorentz_translation_x(length) * lorentz_rotation(std::numbers::pi + turn);
    }
  }
  return points;
}

double developed_path_length(const HalfedgeMesh& m, const EdgeData<double>& l, const std::vector<Index>& path,
                             Background background) {
  if (path.size() == 1) return l[HalfedgeMesh::edge(path[0])];
  const Eigen::Vector3d end = developed_path(m, l, path, background).back();
  // Hyperbolic: sinh d = the spatial norm of a point at distance d from the origin, exact for
  // short distances, where acosh of the time coordinate would lose half the digits.
  const double r = std::hypot(end.x(), end.y());
  return background == Background::Euclidean ? r : std::asinh(r);
}

}  // namespace erlangen
