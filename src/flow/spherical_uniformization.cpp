#include "erlangen/flow/spherical_uniformization.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/core/parallel.hpp"
#include "erlangen/core/stopwatch.hpp"
#include "erlangen/flow/quad_flat_metric.hpp"
#include "erlangen/flow/vertex_scaling.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/geodesic_distance.hpp"
#include "erlangen/layout/flat_layout.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace erlangen {

const char* sphere_flip_policy_name(SphereFlipPolicy policy) {
  switch (policy) {
    case SphereFlipPolicy::Never: return "never";
    case SphereFlipPolicy::WhenBlocked: return "when-blocked";
    case SphereFlipPolicy::Always: return "always";
  }
  return "?";
}

std::vector<double> vertex_areas(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  const FaceData<double> areas = face_areas(mesh, lengths);
  std::vector<double> result(mesh.vertex_count(), 0.0);
  for (Index f = 0; f < mesh.face_count(); ++f)
    for (Index v : mesh.face_vertices(f)) result[v] += areas[f] / 3;
  return result;
}

namespace {

// The smallest Delaunay margin pi - (angle at p + angle at k) over the link edges of p.
double puncture_margin(const HalfedgeMesh& mesh, const HalfedgeData<double>& angle, Index p) {
  double worst = std::numbers::pi;
  const Index first = mesh.vertex_halfedge(p);
  Index h = first;
  do {  // face (p, i, j) of h = p -> i; link edge i -> j = next(h), its other face (j, i, k)
    const Index t = HalfedgeMesh::twin(mesh.next(h));
    if (!mesh.is_boundary_halfedge(t)) worst = std::min(worst, std::numbers::pi - angle[h] - angle[mesh.prev(t)]);
    h = mesh.next_outgoing(h);
  } while (h != first);
  return worst;
}

// The `count` vertices of largest margin, best first.
std::vector<Index> ranked_punctures(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, std::size_t count) {
  const HalfedgeData<double> angle = corner_angles(mesh, lengths);
  std::vector<std::pair<double, Index>> ranked;
  for (Index v = 0; v < mesh.vertex_count(); ++v) ranked.emplace_back(-puncture_margin(mesh, angle, v), v);
  count = std::min(count, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + count, ranked.end());
  std::vector<Index> result;
  for (std::size_t i = 0; i < count; ++i) result.push_back(ranked[i].second);
  return result;
}

}  // namespace

Index choose_puncture_vertex(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                             const std::vector<Index>& candidates) {
  const HalfedgeData<double> angle = corner_angles(mesh, lengths);
  Index best = candidates.empty() ? 0 : candidates[0];
  double best_margin = -std::numeric_limits<double>::infinity();
  auto consider = [&](Index v) {
    const double m = puncture_margin(mesh, angle, v);
    if (m > best_margin) best = v, best_margin = m;
  };
  if (candidates.empty())
    for (Index v = 0; v < mesh.vertex_count(); ++v) consider(v);
  else
    for (Index v : candidates) consider(v);
  return best;
}

namespace {

// The mesh without the faces at p, with p's index removed (vertex v > p becomes v - 1), and the
// input edge of every disk edge.
struct PuncturedDisk {
  HalfedgeMesh mesh;
  std::vector<Index> original_edge;  // disk edge -> input edge
  std::vector<Index> disk_face;      // input face -> disk face, kInvalidIndex at p
  std::vector<Index> source_face;    // disk face -> input face
};

PuncturedDisk puncture(const HalfedgeMesh& mesh, Index p) {
  std::vector<Triangle> triangles;
  std::vector<Index> source_face;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    Triangle t = mesh.face_vertices(f);
    if (t[0] == p || t[1] == p || t[2] == p) continue;
    for (Index& v : t) v -= v > p ? 1 : 0;
    triangles.push_back(t);
    source_face.push_back(f);
  }
  PuncturedDisk disk;
  disk.mesh = HalfedgeMesh::from_triangles(triangles, mesh.vertex_count() - 1);
  disk.disk_face.assign(mesh.face_count(), kInvalidIndex);
  for (Index f = 0; f < Index(source_face.size()); ++f) disk.disk_face[source_face[f]] = f;
  disk.source_face = source_face;
  disk.original_edge.assign(disk.mesh.edge_count(), kInvalidIndex);
  for (Index f = 0; f < disk.mesh.face_count(); ++f) {
    Index h = disk.mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = disk.mesh.next(h)) {
      const Index tail = disk.mesh.tail(h) + (disk.mesh.tail(h) >= p ? 1 : 0);
      Index g = mesh.face_halfedge(source_face[f]);
      while (mesh.tail(g) != tail) g = mesh.next(g);
      disk.original_edge[HalfedgeMesh::edge(h)] = HalfedgeMesh::edge(g);
    }
  }
  return disk;
}

// The flat metric of the punctured disk from u0 (the Dirichlet values on `flow.fixed_vertices`).
// Without flips, a start that turns faces inside out (fast-marching distances are not Euclidean
// ones; near-degenerate faces of a scanned mesh) is pulled towards the constant c, the link's
// mean: at t = 0 only the faces at the link change, scaled by l_geometric-mean / l_pi, the input
// metric elsewhere. The largest valid t of 1, 1/2, ..., 1/64, 0 is the start (`start_blend`).
// With flips every start is valid: the Delaunay triangulation of any u satisfies the triangle
// inequalities; `start_blend` is left as it is (after a fixed attempt, the start was its end point).
FlowResult punctured_disk_flow(const HalfedgeMesh& disk, const EdgeData<double>& lengths, Eigen::VectorXd u0,
                               const FlowOptions& flow, bool flips, double& start_blend) {
  VertexScalingProblem problem(disk, lengths, Background::Euclidean, flips);
  if (!flips && !problem.valid(u0)) {
    double c = 0;
    for (Index v : flow.fixed_vertices) c += u0[v] / double(flow.fixed_vertices.size());
    std::vector<char> fixed(disk.vertex_count(), 0);
    for (Index v : flow.fixed_vertices) fixed[v] = 1;
    for (double t = 0.5;; t = t > 1.0 / 64 ? t / 2 : 0.0) {
      Eigen::VectorXd blend = u0;
      for (Index v = 0; v < disk.vertex_count(); ++v)
        if (!fixed[v]) blend[v] = c + t * (u0[v] - c);
      if (problem.valid(blend)) {
        u0 = blend;
        start_blend = t;
        break;
      }
      if (t == 0.0) break;  // no valid start of this family: the flow reports the invalid start
    }
  }
  FlowResult result = ricci_flow(problem, u0, flow);
  // As vertex_scaling_flow does: the flips from `disk` to T', which the common refinement replays.
  if (result.triangulation) result.flip_log = problem.flip_log();
  return result;
}

}  // namespace

namespace {

// Below this the double filter's products may be subnormal, where rounding is not relative.
constexpr double kFilterMinPermanent = 1e-280;

// The sign of a determinant formed in double from inputs rounded to double, where it is certain:
// +1 or -1 when |det| is above 8 eps = 16 u of its permanent (the sum of its products'
// magnitudes), which bounds the rounding of the inputs, products and sums; 0 when it is not,
// for the caller to decide in quad.
int certain_sign(double det, double permanent) {
  if (permanent > kFilterMinPermanent && std::abs(det) > 8 * std::numeric_limits<double>::epsilon() * permanent)
    return det > 0 ? 1 : -1;
  return 0;
}

// Orientation w.r.t. the outward normal: for a chord triangle abc of the unit sphere,
// ((b - a) x (c - a)) . a = det(a, b, c), the same dotted with b or c. The form with the
// differences keeps a small face's digits; det(a, b, c) itself cancels them, and on double
// positions calls faces inverted that are not.
//
// The sign is first taken from the differences rounded to double, where it is certain: rounding
// the inputs (relative u = 2^-53 each) and the double products and sums moves the determinant by
// at most ~8.1 u times its permanent sum_i |a_i| (|ab_j ac_k| + |ab_k ac_j|); above 16 u times
// that, the double sign is the sign of the exact determinant of the quad values, and so the one
// quad computes (whose own error is ~1e-34 of the permanent). Only faces nearer to degenerate
// than that are decided in quad: the same answers, for a fraction of the software-quad
// operations.
bool faces_outward(const QuadPoint& a, const QuadPoint& b, const QuadPoint& c) {
  const QuadPoint ab = b - a, ac = c - a;
  const Vec3 a_d = a.cast<double>(), ab_d = ab.cast<double>(), ac_d = ac.cast<double>();
  const double det = a_d.dot(ab_d.cross(ac_d));
  const double permanent = std::abs(a_d.x()) * (std::abs(ab_d.y() * ac_d.z()) + std::abs(ab_d.z() * ac_d.y())) +
                           std::abs(a_d.y()) * (std::abs(ab_d.z() * ac_d.x()) + std::abs(ab_d.x() * ac_d.z())) +
                           std::abs(a_d.z()) * (std::abs(ab_d.x() * ac_d.y()) + std::abs(ab_d.y() * ac_d.x()));
  if (const int sign = certain_sign(det, permanent)) return sign > 0;
  return a.dot(ab.cross(ac)) > 0;
}

// Near the pole (the puncture's image) a piece's curved image, bounded by arcs of circles through
// the pole, can have corners whose chord triangle faces the centre (a sliver piece close to the
// pole, inside its own circumcircle). Such
// pieces are split in the plane at their edges' midpoints, red-green (a face with two or three
// split edges is split into four, with one into two; the puncture's star only across its link
// edge), which keeps every new vertex on its edge's true curve and the pieces similar to
// themselves, until no piece faces the centre or after max_rounds (a piece still inverted then
// is reported; 6 rounds make at most 4^6 faces of one). Returns the faces split.
template <class ToSphere>
Index split_pieces_facing_the_centre(std::vector<Triangle>& tri, std::vector<Index>& twin,
                                     std::vector<Index>& input_face, std::vector<Index>& final_face,
                                     std::vector<QuadPoint2>& plane, std::vector<QuadPoint>& x, Index p,
                                     const ToSphere& to_sphere, int& rounds, int max_rounds = 6) {
  Index split = 0;
  for (rounds = 0; rounds < max_rounds; ++rounds) {
    const Index corners = 3 * Index(tri.size());
    std::vector<char> marked(std::size_t(corners), 0);
    auto corner_tail = [&](Index c) { return tri[std::size_t(c / 3)][std::size_t(c % 3)]; };
    auto corner_head = [&](Index c) { return tri[std::size_t(c / 3)][std::size_t((c % 3 + 1) % 3)]; };
    auto mark = [&](Index c) {
      if (corner_tail(c) == p || corner_head(c) == p) return false;  // an edge to infinity in the plane
      const bool was = marked[std::size_t(c)];
      marked[std::size_t(c)] = 1, marked[std::size_t(twin[std::size_t(c)])] = 1;
      return !was;
    };
    bool any = false;
    for (Index f = 0; f < Index(tri.size()); ++f) {
      const Triangle& t = tri[std::size_t(f)];
      // A face of the puncture's star is the input's own chord triangle (its edges are exact); a
      // split across its link edge would not turn it (its corners stay the input's), so only
      // pieces start a split.
      if (t[0] == p || t[1] == p || t[2] == p) continue;
      if (faces_outward(x[std::size_t(t[0])], x[std::size_t(t[1])], x[std::size_t(t[2])])) continue;
      any = true;
      for (int k = 0; k < 3; ++k) mark(3 * f + k);
    }
    if (!any) break;
    for (bool changed = true; changed;) {  // red where two sides split
      changed = false;
      for (Index f = 0; f < Index(tri.size()); ++f) {
        const int count = marked[std::size_t(3 * f)] + marked[std::size_t(3 * f + 1)] + marked[std::size_t(3 * f + 2)];
        if (count == 2)
          for (int k = 0; k < 3; ++k) changed |= mark(3 * f + k);
      }
    }
    std::vector<Index> mid(std::size_t(corners), kInvalidIndex);
    for (Index c = 0; c < corners; ++c) {
      if (!marked[std::size_t(c)] || mid[std::size_t(c)] != kInvalidIndex) continue;
      const QuadPoint2 w = Quad(0.5) * (plane[std::size_t(corner_tail(c))] + plane[std::size_t(corner_head(c))]);
      mid[std::size_t(c)] = mid[std::size_t(twin[std::size_t(c)])] = Index(x.size());
      plane.push_back(w);
      x.push_back(to_sphere(w));
    }
    // New corners: whole[c] for an unsplit side, first[c] (tail -> mid) and second[c] (mid -> head).
    std::vector<Index> whole(std::size_t(corners), kInvalidIndex), first(whole), second(whole);
    std::vector<Triangle> new_tri;
    std::vector<Index> new_twin, new_input, new_final;
    auto add = [&](Index f, Index a, Index b, Index c) {
      new_tri.push_back({a, b, c});
      new_twin.resize(new_twin.size() + 3, kInvalidIndex);
      new_input.push_back(input_face[std::size_t(f)]), new_final.push_back(final_face[std::size_t(f)]);
      return 3 * Index(new_tri.size() - 1);
    };
    auto glue = [&](Index a, Index b) { new_twin[std::size_t(a)] = b, new_twin[std::size_t(b)] = a; };
    for (Index f = 0; f < Index(tri.size()); ++f) {
      const Triangle v = tri[std::size_t(f)];
      const Index c0 = 3 * f;
      const int count = marked[std::size_t(c0)] + marked[std::size_t(c0 + 1)] + marked[std::size_t(c0 + 2)];
      if (count == 0) {
        const Index n = add(f, v[0], v[1], v[2]);
        for (int k = 0; k < 3; ++k) whole[std::size_t(c0 + k)] = n + k;
      } else if (count == 1) {
        int k = 0;
        while (!marked[std::size_t(c0 + k)]) ++k;
        const Index a = v[k], b = v[(k + 1) % 3], o = v[(k + 2) % 3], m = mid[std::size_t(c0 + k)];
        const Index n1 = add(f, a, m, o), n2 = add(f, m, b, o);
        first[std::size_t(c0 + k)] = n1, second[std::size_t(c0 + k)] = n2;
        glue(n1 + 1, n2 + 2);
        whole[std::size_t(c0 + (k + 2) % 3)] = n1 + 2, whole[std::size_t(c0 + (k + 1) % 3)] = n2 + 1;
        ++split;
      } else {
        const Index m0 = mid[std::size_t(c0)], m1 = mid[std::size_t(c0 + 1)], m2 = mid[std::size_t(c0 + 2)];
        const Index n0 = add(f, v[0], m0, m2), n1 = add(f, m0, v[1], m1), n2 = add(f, m2, m1, v[2]),
                    n3 = add(f, m0, m1, m2);
        first[std::size_t(c0)] = n0, second[std::size_t(c0)] = n1;
        first[std::size_t(c0 + 1)] = n1 + 1, second[std::size_t(c0 + 1)] = n2 + 1;
        first[std::size_t(c0 + 2)] = n2 + 2, second[std::size_t(c0 + 2)] = n0 + 2;
        glue(n0 + 1, n3 + 2), glue(n1 + 2, n3), glue(n2, n3 + 1);
        ++split;
      }
    }
    for (Index c = 0; c < corners; ++c) {
      const Index t = twin[std::size_t(c)];
      if (t < c) continue;
      if (marked[std::size_t(c)]) {
        glue(first[std::size_t(c)], second[std::size_t(t)]), glue(second[std::size_t(c)], first[std::size_t(t)]);
      } else {
        glue(whole[std::size_t(c)], whole[std::size_t(t)]);
      }
    }
    tri = std::move(new_tri), twin = std::move(new_twin), input_face = std::move(new_input),
    final_face = std::move(new_final);
  }
  return split;
}

// SphereRefinement (see the header): the disk's common refinement, placed from T''s layout
// (`layout`, per disk vertex) and mapped by `to_sphere` (projection and centring; the input's
// vertices are taken as already mapped, `vertex_image`), closed up
// with the puncture's star. A crossing at t along T' halfedge 2e is (1 - t) x_tail + t x_head:
// in a flat metric the chord coordinates of common_refinement.hpp are affine in the plane.
template <class ToSphere>
SphereRefinement refine_on_sphere(const HalfedgeMesh& mesh, const PuncturedDisk& disk, const HalfedgeMesh& final_disk,
                                  const FlowResult& flow, const EdgeData<double>& disk_lengths, Index p,
                                  const std::vector<QuadPoint>& vertex_image, const ToSphere& to_sphere,
                                  const QuadFlatLayout& layout) {
  const Stopwatch clock;
  SphereRefinement result;
  result.disk = common_refinement(disk.mesh, final_disk, flow.lengths, Background::Euclidean, flow.flip_log,
                                  disk_lengths, flow.u);
  if (!result.disk.valid) return result;
  const CommonRefinement& r = result.disk;
  const Index V = mesh.vertex_count();
  auto to_input = [&](Index v) -> Index {  // refinement vertex -> vertex of the closed refinement
    return v < r.input_vertices ? v + (v >= p ? 1 : 0) : V + (v - r.input_vertices);
  };
  std::vector<QuadPoint> x = vertex_image;  // the input's vertices, the puncture included
  x.resize(std::size_t(V + Index(r.crossings.size())));
  std::vector<QuadPoint2> plane(x.size(), QuadPoint2(Quad(0), Quad(0)));  // unused at p
  for (Index v = 0; v < r.input_vertices; ++v) plane[std::size_t(to_input(v))] = layout.position[std::size_t(v)];
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    const Index g = HalfedgeMesh::edge_halfedge(r.crossings[k].final_edge);
    const Quad t = r.crossings[k].t;
    const QuadPoint2 w = (Quad(1) - t) * layout.position[std::size_t(final_disk.tail(g))] +
                         t * layout.position[std::size_t(final_disk.head(g))];
    plane[std::size_t(V) + k] = w;
    x[std::size_t(V) + k] = to_sphere(w);
  }

  // Triangles and gluing: the refinement's corners (face f's halfedges in order are corners
  // 3f, 3f+1, 3f+2), then the star's faces, glued to the refinement's boundary and to each other.
  std::vector<Triangle> triangles;
  std::vector<Index> corner_of(std::size_t(r.mesh.halfedge_count()), kInvalidIndex);
  for (Index f = 0; f < r.mesh.face_count(); ++f) {
    Index h = r.mesh.face_halfedge(f);
    Triangle t;
    for (int k = 0; k < 3; ++k, h = r.mesh.next(h))
      corner_of[std::size_t(h)] = 3 * f + k, t[k] = to_input(r.mesh.tail(h));
    triangles.push_back(t);
    result.input_face.push_back(disk.source_face[std::size_t(r.input_face[std::size_t(f)])]);
    result.final_face.push_back(r.final_face[std::size_t(f)]);
  }
  std::vector<Index> twin(3 * triangles.size(), kInvalidIndex);
  std::map<std::pair<Index, Index>, Index> open;  // directed edge (tail, head) -> its corner, not yet glued
  for (Index h = 0; h < r.mesh.halfedge_count(); ++h) {
    if (r.mesh.is_boundary_halfedge(h)) continue;
    const Index t = HalfedgeMesh::twin(h);
    if (r.mesh.is_boundary_halfedge(t))
      open[{to_input(r.mesh.tail(h)), to_input(r.mesh.head(h))}] = corner_of[std::size_t(h)];
    else twin[std::size_t(corner_of[std::size_t(h)])] = corner_of[std::size_t(t)];
  }
  for (Index f = 0; f < mesh.face_count(); ++f) {
    if (disk.disk_face[std::size_t(f)] != kInvalidIndex) continue;
    const Triangle t = mesh.face_vertices(f);
    const Index face = Index(triangles.size());
    triangles.push_back(t);
    twin.resize(twin.size() + 3, kInvalidIndex);
    result.input_face.push_back(f);
    result.final_face.push_back(kInvalidIndex);
    for (int k = 0; k < 3; ++k) {
      const Index c = 3 * face + k;
      const auto other = open.find({t[(k + 1) % 3], t[k]});
      if (other != open.end()) {
        twin[std::size_t(c)] = other->second, twin[std::size_t(other->second)] = c;
        open.erase(other);
      } else {
        open[{t[k], t[(k + 1) % 3]}] = c;
      }
    }
  }
  if (!open.empty()) {
    result.disk.valid = false;
    result.disk.reason =
        "the puncture's star does not close the disk's refinement (" + std::to_string(open.size()) + " open edges)";
    return result;
  }
  result.subdivided_pieces = split_pieces_facing_the_centre(triangles, twin, result.input_face, result.final_face,
                                                            plane, x, p, to_sphere, result.subdivision_rounds);
  result.mesh = HalfedgeMesh::from_glued_corners(triangles, Index(x.size()), twin);
  result.positions.resize(x.size());
  for (std::size_t v = 0; v < x.size(); ++v)
    result.positions[v] = Vec3(double(x[v].x()), double(x[v].y()), double(x[v].z()));
  for (const Triangle& t : triangles)
    if (!faces_outward(x[std::size_t(t[0])], x[std::size_t(t[1])], x[std::size_t(t[2])])) ++result.inverted_pieces;
  result.seconds = clock.seconds();
  return result;
}

SphericalUniformization map_punctured_at(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                         const SphericalUniformizationOptions& options, Index p) {
  SphericalUniformization result;
  result.puncture_vertex = p;

  const PuncturedDisk disk = puncture(mesh, p);
  EdgeData<double> disk_lengths(disk.mesh);
  for (Index e = 0; e < disk.mesh.edge_count(); ++e) disk_lengths[e] = lengths[disk.original_edge[e]];

  // The start: u_i = -2 ln d_i with d_i the distance from p (see the options), which meets the
  // Dirichlet condition u_i = -lambda_pi on the link exactly (d_i = l_pi there).
  const std::vector<double> distance =
      options.positions.size() == std::size_t(mesh.vertex_count())
          ? [&] {
              std::vector<double> d(mesh.vertex_count());
              for (Index v = 0; v < mesh.vertex_count(); ++v) d[v] = (options.positions[v] - options.positions[p]).norm();
              return d;
            }()
          : fast_marching_distance(mesh, lengths, p);
  double mean_log = 0;  // a global shift of u keeps the link lengths near the input's
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (v != p) mean_log += std::log(distance[v]) / double(mesh.vertex_count() - 1);
  FlowOptions flow = options.flow;
  flow.fixed_vertices.clear();
  Eigen::VectorXd u0(disk.mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (v != p) u0[v - (v > p ? 1 : 0)] = 2 * (mean_log - std::log(distance[v]));
  Index h = mesh.vertex_halfedge(p);
  const Index first = h;
  do {
    const Index v = mesh.head(h);
    u0[v - (v > p ? 1 : 0)] = 2 * (mean_log - std::log(lengths[HalfedgeMesh::edge(h)]));
    flow.fixed_vertices.push_back(v - (v > p ? 1 : 0));
    h = mesh.next_outgoing(h);
  } while (h != first);
  result.link_vertices = Index(flow.fixed_vertices.size());
  auto run = [&](bool flips, const Eigen::VectorXd& start, const FlowOptions& flow_options) {
    result.delaunay_flips = flips;
    result.flow = punctured_disk_flow(disk.mesh, disk_lengths, start, flow_options, flips, result.start_blend);
  };
  // WhenBlocked: the fixed attempt pays only when it converges as Newton does, in a few dozen
  // steps that the line search seldom cuts. Steps the triangle inequality keeps cutting (a
  // triangle degenerating) or a crawl at capped steps end it early, and the flipping flow, which
  // always has a solution, goes on from where it stopped.
  FlowOptions fixed_attempt = flow;
  if (options.flips == SphereFlipPolicy::WhenBlocked) {
    fixed_attempt.blocked_step_limit = 2;
    fixed_attempt.blocked_cut_fraction = 0.25;
    constexpr int budget = 30;  // the shared meshes whose fixed flow converges take 7-11 steps
    fixed_attempt.max_iterations = flow.max_iterations > 0 ? std::min(flow.max_iterations, budget) : budget;
  }
  run(options.flips == SphereFlipPolicy::Always, u0, options.flips == SphereFlipPolicy::Always ? flow : fixed_attempt);
  if (!result.flow.converged() && options.flips == SphereFlipPolicy::WhenBlocked) {
    result.fixed_flow_failure = std::string(flow_status_name(result.flow.status)) + ": " + result.flow.reason;
    const FlowResult fixed = std::move(result.flow);
    // From where the fixed flow stopped: a valid metric of lower energy, nearer the solution
    // than u0.
    Eigen::VectorXd start = u0;
    if (fixed.u.size() == disk.mesh.vertex_count())
      for (Index v = 0; v < disk.mesh.vertex_count(); ++v) start[v] = fixed.u[v];
    run(true, start, flow);
    result.flow.seconds += fixed.seconds;  // the time spent on the attempt counts
    result.flow.timings += fixed.timings;
    result.flow.symbolic_analyses += fixed.symbolic_analyses;
    result.flow.factorizations += fixed.factorizations;
    result.flow.cg_iterations += fixed.cg_iterations;
  }
  if (!result.flow.converged()) {
    result.reason = "the flat metric of the punctured sphere did not converge (" +
                    std::string(flow_status_name(result.flow.status)) + "): " + result.flow.reason;
    return result;
  }

  // T' (the disk itself without flips) places every vertex; the input's faces are drawn between
  // them. From the layout to the centred sphere everything is in quad, and so is the metric
  // itself when the double layout misses (quad_flat_metric.hpp, layout_flat_disk_quad): the map
  // squeezes thin parts of scans to 1e-11 of the sphere, whose edges double coordinates keep only
  // to ~1e-5, and the flow's double residual leaves the developing map open by more than that
  // there. Positions are rounded to double for the output only; the chord lengths, the
  // orientation test and the distortion use the quad positions.
  const HalfedgeMesh& final_disk = result.flow.triangulation ? *result.flow.triangulation : disk.mesh;
  const Stopwatch quad_clock;
  QuadFlatLayout layout;
  {
    const EdgeData<double>& flat = result.flow.lengths;
    FlatLayout in_double = layout_flat_disk(final_disk, [&](Index g) { return flat[HalfedgeMesh::edge(g)]; });
    result.double_layout_edge_error = in_double.max_relative_edge_error;
    result.quad_precision = options.quad_precision == SphereQuadPrecision::Always ||
                            !(in_double.max_relative_edge_error <= options.max_double_layout_error);
    if (!result.quad_precision) {
      layout.max_relative_edge_error = in_double.max_relative_edge_error;
      layout.position.reserve(in_double.position.size());
      for (const Eigen::Vector2d& z : in_double.position) layout.position.emplace_back(Quad(z.x()), Quad(z.y()));
    }
  }
  if (result.quad_precision) {
    const QuadFlatMetric metric = polish_flat_metric_in_quad(final_disk, result.flow.lengths, flow.fixed_vertices);
    result.quad_polish_steps = metric.steps;
    result.flat_curvature_in_quad = metric.initial_max_curvature;
    result.polished_flat_curvature = metric.max_curvature;
    result.quad_polish_correction = metric.max_correction;
    layout = layout_flat_disk_quad(final_disk, [&](Index g) { return metric.length[HalfedgeMesh::edge(g)]; });
  }
  result.max_layout_edge_error = layout.max_relative_edge_error;
  // The sign of the layout's orientation, certain in double above 16 u of the permanent (as in
  // faces_outward: certain_sign), else in quad; +1, 0 or -1.
  auto orientation = [](const QuadPoint2& a, const QuadPoint2& b, const QuadPoint2& c) -> int {
    const QuadPoint2 ab = b - a, ac = c - a;
    const double x1 = double(ab.x()), y1 = double(ab.y()), x2 = double(ac.x()), y2 = double(ac.y());
    const double det = x1 * y2 - y1 * x2, permanent = std::abs(x1 * y2) + std::abs(y1 * x2);
    if (const int sign = certain_sign(det, permanent)) return sign;
    const Quad q = ab.x() * ac.y() - ab.y() * ac.x();
    return q > 0 ? 1 : q < 0 ? -1 : 0;
  };
  // An input face laid out clockwise folds the map over: the flat metric is not an embedding there.
  // The quad loops from here on are per element and run in parallel (software quad arithmetic is
  // most of this stage's time; the results are the same bits as serially).
  Index flipped_layout_faces = 0;
#pragma omp parallel for schedule(static) reduction(+ : flipped_layout_faces) if (disk.mesh.face_count() >= kMinParallelItems)
  for (Index f = 0; f < disk.mesh.face_count(); ++f) {
    const Triangle t = disk.mesh.face_vertices(f);
    if (orientation(layout.position[t[0]], layout.position[t[1]], layout.position[t[2]]) <= 0) ++flipped_layout_faces;
  }
  result.flipped_layout_faces = flipped_layout_faces;
  // Without flips every input face is a face of the laid-out metric, so a fold means the flat
  // metric is not an embedding: a failure. With flips the input's faces are only drawn straight
  // between exact vertex positions, which folds where the map is far from conformal at the
  // input's resolution (thin tubes a few edges round, squeezed by orders of magnitude); the
  // input is then drawn as its common refinement with T' (refine_on_sphere), which does not fold.
  if (result.flipped_layout_faces > 0 && !result.delaunay_flips) {
    result.reason = std::to_string(result.flipped_layout_faces) + " faces of the planar layout are folded over";
    return result;
  }

  // A similarity of the plane is a Möbius map of the sphere fixing the pole, so it changes
  // nothing after centering; it only spreads the points before it: the median vertex to the
  // origin and the median distance to 1 (read off the double roundings, applied in quad).
  const std::size_t n = layout.position.size();
  Quad median_x = 0, median_y = 0, scale = 1;
  {
    std::vector<double> xs(n), ys(n);
    for (std::size_t i = 0; i < n; ++i) xs[i] = double(layout.position[i].x()), ys[i] = double(layout.position[i].y());
    std::nth_element(xs.begin(), xs.begin() + n / 2, xs.end());
    std::nth_element(ys.begin(), ys.begin() + n / 2, ys.end());
    median_x = xs[n / 2], median_y = ys[n / 2];
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i)
      r[i] = std::hypot(double(layout.position[i].x() - median_x), double(layout.position[i].y() - median_y));
    std::nth_element(r.begin(), r.begin() + n / 2, r.end());
    if (r[n / 2] > 0) scale = r[n / 2];
  }
  // Inverse stereographic projection from the south pole, which keeps the outward orientation
  // (near the north pole, z = 0, the map is (2x, 2y, 1)); the puncture goes to the south pole.
  auto project = [&](const QuadPoint2& w) -> QuadPoint {
    const Quad x = (w.x() - median_x) / scale, y = (w.y() - median_y) / scale, r2 = x * x + y * y;
    return QuadPoint(2 * x, 2 * y, 1 - r2) / (1 + r2);
  };
  std::vector<QuadPoint> sphere(mesh.vertex_count());
#pragma omp parallel for schedule(static) if (mesh.vertex_count() >= kMinParallelItems)
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    sphere[v] = v == p ? QuadPoint(0, 0, -1) : project(layout.position[v - (v > p ? 1 : 0)]);

  const MobiusCentering centred = mobius_center(sphere, vertex_areas(mesh, lengths), options.centering);
  result.positions = centred.points;
  result.centroid = centred.centroid;
  result.centering_iterations = centred.iterations;
  result.centered = centred.converged;
  if (!centred.converged) {
    result.reason = "Möbius centering did not converge (|centroid| = " + std::to_string(centred.centroid.norm()) +
                    " after " + std::to_string(centred.iterations) + " iterations)";
    return result;
  }
  const std::vector<QuadPoint>& x = centred.quad_points;
  Index straight_inverted_faces = 0;
#pragma omp parallel for schedule(static) reduction(+ : straight_inverted_faces) if (mesh.face_count() >= kMinParallelItems)
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    if (!faces_outward(x[t[0]], x[t[1]], x[t[2]])) ++straight_inverted_faces;
  }
  result.straight_inverted_faces = straight_inverted_faces;
  result.inverted_faces = result.straight_inverted_faces;
  const bool folded = result.flipped_layout_faces > 0 || result.straight_inverted_faces > 0;
  if (result.delaunay_flips && result.flow.flips > 0 && folded && options.refine_when_folded) {
    result.refinement = refine_on_sphere(
        mesh, disk, final_disk, result.flow, disk_lengths, p, x,
        [&](const QuadPoint2& w) -> QuadPoint {
          const QuadPoint q = project(w);  // normalized first, as mobius_center does
          return apply_mobius_boost(centred.map, q / quad_sqrt(q.squaredNorm()));
        },
        layout);
    result.refinement_used = result.refinement->disk.valid;
    if (result.refinement_used) result.inverted_faces = result.refinement->inverted_pieces;
  }
  if (result.inverted_faces > 0 && !result.delaunay_flips) {
    result.reason = std::to_string(result.inverted_faces) + " faces of the spherical image are inverted";
    return result;
  }
  result.image_lengths = EdgeData<double>(mesh);
#pragma omp parallel for schedule(static) if (mesh.edge_count() >= kMinParallelItems)
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index g = HalfedgeMesh::edge_halfedge(e);
    result.image_lengths[e] =
        std::sqrt(double((x[mesh.tail(g)] - x[mesh.head(g)]).squaredNorm()));  // as exact as quad's root rounded
  }
  result.quad_seconds = quad_clock.seconds();
  result.angle_distortion = corner_angle_distortion(mesh, lengths, result.image_lengths);
  // Cross ratios where both triangles of an input edge survive in T' (the faces at p always do).
  std::vector<char> face_kept(mesh.face_count(), 1);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index d = disk.disk_face[f];
    if (d == kInvalidIndex) continue;
    Index g = disk.mesh.face_halfedge(d);
    for (int k = 0; k < 3; ++k, g = disk.mesh.next(g))
      if (final_disk.next(g) != disk.mesh.next(g) || final_disk.tail(g) != disk.mesh.tail(g)) face_kept[f] = 0;
  }
  std::vector<char> compared(mesh.edge_count(), 0);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    compared[e] = face_kept[mesh.face(2 * e)] && face_kept[mesh.face(2 * e + 1)];
    result.cross_ratio_edges += compared[e];
  }
  // With flips the flow ran in the class of the disk's intrinsic Delaunay triangulation
  // (intrinsic_delaunay.hpp), the one the image's cross ratios keep.
  EdgeData<double> class_lengths = lengths;
  if (result.delaunay_flips) {
    const EdgeData<double> on_disk = delaunay_class_lengths(disk.mesh, disk_lengths);
    for (Index e = 0; e < disk.mesh.edge_count(); ++e) class_lengths[disk.original_edge[e]] = on_disk[e];
  }
  result.max_log_cross_ratio_error = max_log_cross_ratio_change(mesh, class_lengths, result.image_lengths, compared);
  return result;
}

}  // namespace

SphericalUniformization uniformize_sphere(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                          const SphericalUniformizationOptions& options) {
  if (mesh.boundary_loop_count() != 0 || mesh.euler_characteristic() != 2)
    throw TopologyError(
        "the map to the sphere needs a closed surface of genus 0 (Euler characteristic 2), this one has " +
        std::to_string(mesh.boundary_loop_count()) + " boundary loops and Euler characteristic " +
        std::to_string(mesh.euler_characteristic()));
  if (options.puncture_vertex) {
    const Index p = *options.puncture_vertex;
    if (p < 0 || p >= mesh.vertex_count())
      throw std::invalid_argument("puncture vertex " + std::to_string(p) + " out of range");
    return map_punctured_at(mesh, lengths, options, p);
  }
  // The link edges are the disk's boundary and cannot flip, so a triangle whose longest side is a
  // link edge can still degenerate with flips. The next punctures
  // by margin are tried then, with flips from the start (the fixed flow failed already).
  for (Index v : options.puncture_candidates)
    if (v < 0 || v >= mesh.vertex_count())
      throw std::invalid_argument("puncture candidate " + std::to_string(v) + " out of range");
  const std::vector<Index> candidates =
      options.puncture_candidates.empty() ? ranked_punctures(mesh, lengths, 3) : options.puncture_candidates;
  // A converged map can still draw faces facing the centre: pieces near the pole that the
  // refinement's splits do not turn, or a face of the puncture's star (the input's own chord
  // triangle, which no split turns); a 400-face sliver cigar keeps 79 at one puncture, 0 at
  // another (SphericalUniformization.RetriesAtTheNextPunctureWhenTheDrawingIsInverted). The pole
  // moves with the puncture, so that case is retried too, and the map with the fewest kept.
  auto inverted = [](const SphericalUniformization& map) { return map.converged() && map.inverted_faces > 0; };
  SphericalUniformizationOptions attempt = options;
  SphericalUniformization result;
  std::string earlier;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    SphericalUniformization next = map_punctured_at(mesh, lengths, attempt, candidates[i]);
    next.puncture_attempts = int(i + 1);
    // Keep the earlier inverted map when this one is no better (a failure, or as many inverted faces).
    const bool keep_earlier =
        i > 0 && inverted(result) && (!next.converged() || next.inverted_faces >= result.inverted_faces);
    const std::string why = !next.flow.converged() ? next.reason
                            : inverted(next)
                                ? std::to_string(next.inverted_faces) + " faces of the drawn sphere face its centre"
                                : std::string();
    if (keep_earlier) {
      result.puncture_attempts = next.puncture_attempts;
    } else {
      result = std::move(next);
    }
    if (why.empty() || options.flips == SphereFlipPolicy::Never || i + 1 == candidates.size()) break;
    earlier += (earlier.empty() ? "" : "; ") + std::string("puncture ") + std::to_string(candidates[i]) + ": " + why;
    attempt.flips = SphereFlipPolicy::Always;
  }
  if (result.puncture_attempts > 1) result.earlier_punctures_failure = earlier;
  return result;
}

Outcome SphericalUniformization::outcome() const {
  if (converged()) return Outcome::success();
  return Outcome::failure(flow.status == FlowStatus::NoSolution ? Status::NoSolution : Status::NotConverged,
                          "the map to the sphere failed: " + reason);
}

}  // namespace erlangen
