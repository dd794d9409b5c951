#include "tutte_chord.hpp"

#include "erlangen/linalg/sparse_cholesky.hpp"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace erlangen::detail {

namespace {

using Point = Eigen::Vector2d;

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// The component of `disk` holding `seed`'s faces; empty failure string when it is a disk.
std::string collect_component(const HalfedgeMesh& disk, Index seed, std::vector<Index>& vertices, DiskEmbedding& c,
                              std::vector<Index>& boundary_loop) {
  c.member.assign(disk.vertex_count(), 0);
  c.boundary.assign(disk.vertex_count(), 0);
  std::vector<char> face_seen(disk.face_count(), 0);
  std::vector<Index> stack{seed};
  c.member[seed] = 1;
  vertices.push_back(seed);
  Index edges2 = 0;  // halfedges with a face, plus boundary halfedges: twice the edge count
  while (!stack.empty()) {
    const Index v = stack.back();
    stack.pop_back();
    const Index start = disk.vertex_halfedge(v);
    Index h = start;
    do {
      edges2 += 1;
      if (disk.is_boundary_halfedge(h) || disk.is_boundary_halfedge(HalfedgeMesh::twin(h))) c.boundary[v] = 1;
      if (!disk.is_boundary_halfedge(h) && !face_seen[disk.face(h)]) face_seen[disk.face(h)] = 1, ++c.faces;
      const Index w = disk.head(h);
      if (!c.member[w]) c.member[w] = 1, vertices.push_back(w), stack.push_back(w);
      h = disk.next_outgoing(h);
    } while (h != start);
  }
  const long euler = long(vertices.size()) - long(edges2 / 2) + long(c.faces);
  if (euler != 1) return "the region is not a disk (Euler characteristic " + std::to_string(euler) + ")";
  Index boundary_vertices = 0;
  for (Index v : vertices) boundary_vertices += c.boundary[v];
  const Index hb = disk.prev_outgoing(disk.vertex_halfedge(seed));
  Index start = hb;
  if (!disk.is_boundary_halfedge(start)) {
    for (Index v : vertices)
      if (c.boundary[v]) {
        start = disk.prev_outgoing(disk.vertex_halfedge(v));
        break;
      }
  }
  Index h = start;
  do {
    boundary_loop.push_back(h);
    h = disk.next(h);
  } while (h != start && boundary_loop.size() <= std::size_t(boundary_vertices));
  if (Index(boundary_loop.size()) != boundary_vertices)
    return "the region has " + std::to_string(boundary_vertices) + " boundary vertices but its boundary loop " +
           std::to_string(boundary_loop.size()) + " (not a disk)";
  return {};
}

}  // namespace

DiskEmbedding tutte_embedding(const HalfedgeMesh& disk, Index seed, const std::function<double(Index)>& length) {
  DiskEmbedding c;
  std::vector<Index> vertices, loop;
  c.failure = collect_component(disk, seed, vertices, c, loop);
  if (!c.failure.empty()) return c;
  std::vector<Point>& pos = c.position;
  pos.assign(disk.vertex_count(), Point::Zero());
  double total = 0;
  for (Index h : loop) total += length(h);
  double s = 0;
  for (Index h : loop) {
    // Boundary halfedges run clockwise around the disk (the face is on the other side), so the
    // angle decreases along the loop to keep the faces counter-clockwise.
    const double angle = -2.0 * std::numbers::pi * s / total;
    pos[disk.tail(h)] = Point(std::cos(angle), std::sin(angle));
    s += length(h);
  }
  std::vector<Index> unknown(disk.vertex_count(), kInvalidIndex);
  Index n = 0;
  for (Index v : vertices)
    if (!c.boundary[v]) unknown[v] = n++;
  if (n == 0) return c;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  for (Index v : vertices) {
    if (c.boundary[v]) continue;
    const Index i = unknown[v];
    double degree = 0;
    const Index first = disk.vertex_halfedge(v);
    Index h = first;
    do {
      const Index w = disk.head(h);
      degree += 1;
      if (c.boundary[w]) rhs.row(i) += pos[w].transpose();
      else triplets.emplace_back(i, unknown[w], -1.0);
      h = disk.next_outgoing(h);
    } while (h != first);
    triplets.emplace_back(i, i, degree);
  }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  SparseCholesky solver;
  solver.analyze(laplacian);
  if (!solver.factorize(laplacian)) {
    c.failure = "the Tutte system could not be factorized: " + solver.failure();
    return c;
  }
  const Eigen::VectorXd x = solver.solve(rhs.col(0)), y = solver.solve(rhs.col(1));
  for (Index v : vertices)
    if (!c.boundary[v]) pos[v] = Point(x[unknown[v]], y[unknown[v]]);
  return c;
}

ChordPath tutte_chord_path(const HalfedgeMesh& disk, const std::vector<Index>& from, Index to,
                           const std::function<double(Index)>& length) {
  ChordPath result;
  if (!disk.is_boundary_vertex(to)) {
    result.failure = "the chord's end is not on the boundary";
    return result;
  }
  const DiskEmbedding c = tutte_embedding(disk, to, length);
  if (!c.failure.empty()) {
    result.failure = c.failure;
    return result;
  }
  Index start = kInvalidIndex;
  for (Index v : from)
    if (c.member[v]) start = v;
  if (start == kInvalidIndex || start == to) {
    result.failure = "the chord's start is not in the region of its end";
    return result;
  }
  const std::vector<Point>& pos = c.position;

  // Walk the chord: the sequence of faces it passes and of edges it crosses.
  const Point p0 = pos[start], d = pos[to] - pos[start];
  auto side = [&](Index v) { return cross(d, pos[v] - p0); };
  std::vector<Index> steps_face;  // face of each step
  std::vector<Index> crossed;     // halfedge crossed after steps_face[k], inside that face
  {
    Index best = kInvalidIndex;
    double best_score = -1e300;
    const Index first = disk.vertex_halfedge(start);
    Index h = first;
    do {
      if (!disk.is_boundary_halfedge(h)) {
        const Index a = disk.head(h), b = disk.head(disk.next(h));
        const Point ea = (pos[a] - p0).normalized(), eb = (pos[b] - p0).normalized(), dn = d.normalized();
        const double score = std::min(cross(ea, dn), cross(dn, eb));
        if (score > best_score) best_score = score, best = h;
      }
      h = disk.next_outgoing(h);
    } while (h != first);
    if (best == kInvalidIndex) {
      result.failure = "the chord's start has no face";
      return result;
    }
    steps_face.push_back(disk.face(best));
    const Index a = disk.head(best), b = disk.head(disk.next(best));
    if (a == to || b == to) {
      result.failure = "the chord joins two vertices of one face";
      return result;
    }
    crossed.push_back(disk.next(best));
  }
  for (Index guard = 0;; ++guard) {
    if (guard > c.faces + 8) {
      result.failure = "the chord walk did not reach its end";
      return result;
    }
    const Index g = HalfedgeMesh::twin(crossed.back());
    if (disk.is_boundary_halfedge(g)) {
      result.failure = "the chord left the disk (the embedding is numerically degenerate)";
      return result;
    }
    steps_face.push_back(disk.face(g));
    const Index n1 = disk.next(g), n2 = disk.next(n1);
    const Index cv = disk.head(n1);
    if (cv == to) break;
    // n1 = head(g) -> cv, n2 = cv -> tail(g): with cv on the tail's side the chord leaves
    // through head(g)-cv, otherwise through cv-tail(g).
    const bool c_with_tail = (side(cv) > 0) == (side(disk.tail(g)) > 0);
    crossed.push_back(c_with_tail ? n1 : n2);
  }

  // One interior endpoint per crossed edge, nearer the chord when both are interior.
  std::vector<Index> vertices{start}, faces;
  for (std::size_t k = 0; k < crossed.size(); ++k) {
    const Index a = disk.tail(crossed[k]), b = disk.head(crossed[k]);
    Index pick;
    if (c.boundary[a] && c.boundary[b]) {
      result.failure = "the chord crosses an edge between two boundary vertices";
      return result;
    }
    if (c.boundary[a]) pick = b;
    else if (c.boundary[b]) pick = a;
    else pick = std::abs(side(a)) <= std::abs(side(b)) ? a : b;
    faces.push_back(steps_face[k]);
    vertices.push_back(pick);
  }
  faces.push_back(steps_face.back());
  vertices.push_back(to);

  // Drop repeats and cycles: keep the last visit of every vertex.
  std::vector<Index> kept_vertices, kept_faces;  // kept_faces[k]: face of the step after kept_vertices[k]
  std::unordered_map<Index, std::size_t> last;
  for (std::size_t k = 0; k < vertices.size(); ++k) last[vertices[k]] = k;
  for (std::size_t k = 0; k < vertices.size();) {
    const std::size_t j = last[vertices[k]];
    kept_vertices.push_back(vertices[j]);
    if (j + 1 < vertices.size()) kept_faces.push_back(faces[j]);
    k = j + 1;
  }
  for (std::size_t k = 0; k + 1 < kept_vertices.size(); ++k) {
    const Index u = kept_vertices[k], w = kept_vertices[k + 1], f = kept_faces[k];
    Index found = kInvalidIndex;
    Index h = disk.face_halfedge(f);
    for (int i = 0; i < 3; ++i, h = disk.next(h)) {
      if (disk.tail(h) == u && disk.head(h) == w) found = h;
      else if (disk.tail(h) == w && disk.head(h) == u) found = HalfedgeMesh::twin(h);
    }
    if (found == kInvalidIndex) {
      result.failure = "two consecutive chord vertices do not share their face";
      return result;
    }
    result.halfedges.push_back(found);
  }
  return result;
}

}  // namespace erlangen::detail
