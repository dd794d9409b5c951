#include "erlangen/flow/common_refinement.hpp"

#include "erlangen/core/stopwatch.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace erlangen {

namespace {

// ---- Tracking -------------------------------------------------------------------------------

// The halfedges of one flip before it is made, flip_edge's names: quadrilateral a -> d -> b -> c,
// h = a -> b in F1 = (a, b, c), t = b -> a in F2 = (b, a, d). After it, h = d -> c in F1 = (d, c, a)
// with hp = c -> a and tn = a -> d; t = c -> d in F2 = (c, d, b) with tp = d -> b and hn = b -> c.
struct FlipQuadrilateral {
  Index h, t, hn, hp, tn, tp, f1, f2;
};

// The face a side of the quadrilateral belongs to after the flip.
Index face_after(const FlipQuadrilateral& q, Index side) { return side == q.hp || side == q.tn ? q.f1 : q.f2; }

enum class Role { A, B, C, D };
Role corner_role(const FlipQuadrilateral& q, Index g) {
  if (g == q.h || g == q.tn) return Role::A;
  if (g == q.hn || g == q.t) return Role::B;
  if (g == q.hp) return Role::C;
  if (g == q.tp) return Role::D;
  throw std::logic_error("common refinement: a route's corner is not one of its quadrilateral's");
}
// The corner halfedge (tail at the corner's vertex) of that role in face `face` after the flip.
Index corner_after(const FlipQuadrilateral& q, Role role, Index face) {
  switch (role) {
    case Role::A: return q.tn;
    case Role::B: return q.hn;
    case Role::C: return face == q.f1 ? q.hp : q.t;
    case Role::D: return face == q.f1 ? q.h : q.tp;
  }
  return kInvalidIndex;
}

// Rewrites `route` (which passes through the quadrilateral of q, or is its diagonal) for the flip.
void rewrite_route(const HalfedgeMesh& m, const FlipQuadrilateral& q, EdgeRoute& route) {
  if (route.coincident == q.h || route.coincident == q.t) {
    // The flipped edge itself: it now crosses the new diagonal from a's new face to b's, or back.
    const bool forward = route.coincident == q.h;
    route.coincident = kInvalidIndex;
    route.start = forward ? q.tn : q.hn;
    route.crossed = {forward ? q.h : q.t};
    route.end = forward ? q.hn : q.tn;
    return;
  }
  if (route.coincident != kInvalidIndex) return;
  const std::vector<Index>& c = route.crossed;
  const std::size_t n = c.size();
  auto face_at = [&](std::size_t k) -> Index {
    return k == 0 ? m.face(route.start) : m.face(HalfedgeMesh::twin(c[k - 1]));
  };
  std::vector<Index> out;
  out.reserve(n + 2);
  EdgeRoute next = route;
  for (std::size_t k = 0; k <= n;) {
    const Index face = face_at(k);
    if (face != q.f1 && face != q.f2) {
      if (k < n) out.push_back(c[k]);
      ++k;
      continue;
    }
    // One pass through the quadrilateral: in through a side or from a corner, at most one
    // crossing of the old diagonal, out through a side or into a corner.
    std::size_t j = k;
    if (j < n && (c[j] == q.h || c[j] == q.t)) ++j;
    if (j < n && (c[j] == q.h || c[j] == q.t))
      throw std::logic_error("common refinement: a route crosses one diagonal twice in a row");
    const bool from_corner = k == 0, into_corner = j == n;
    const Index in_side = from_corner ? kInvalidIndex : HalfedgeMesh::twin(c[k - 1]);
    const Index out_side = into_corner ? kInvalidIndex : c[j];
    Index in_face = kInvalidIndex, out_face = kInvalidIndex;
    Role in_role = Role::A, out_role = Role::A;
    if (from_corner) {
      in_role = corner_role(q, route.start);
      if (in_role == Role::A) in_face = q.f1;
      if (in_role == Role::B) in_face = q.f2;
    } else {
      in_face = face_after(q, in_side);
    }
    if (into_corner) {
      out_role = corner_role(q, route.end);
      if (out_role == Role::A) out_face = q.f1;
      if (out_role == Role::B) out_face = q.f2;
    } else {
      out_face = face_after(q, out_side);
    }
    if (in_face == kInvalidIndex && out_face == kInvalidIndex) {
      // From c to d or d to c: the route is the new diagonal.
      if (!(from_corner && into_corner) || in_role == out_role)
        throw std::logic_error("common refinement: a route joins the quadrilateral's free corners mid-way");
      route = EdgeRoute{};
      route.coincident = in_role == Role::C ? q.t : q.h;
      return;
    }
    if (in_face == kInvalidIndex) in_face = out_face;
    if (out_face == kInvalidIndex) out_face = in_face;
    if (from_corner) next.start = corner_after(q, in_role, in_face);
    if (into_corner) next.end = corner_after(q, out_role, out_face);
    if (in_face != out_face) out.push_back(in_face == q.f1 ? q.h : q.t);
    if (!into_corner) out.push_back(out_side);
    k = j + 1;
  }
  next.crossed = std::move(out);
  route = std::move(next);
}

// ---- Geometry -------------------------------------------------------------------------------

double minkowski(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() * b.x() + a.y() * b.y() - a.z() * b.z();
}

// Penner coordinate of a final length: l = e^{lambda/2} is the side of the chord triangle.
double log_length(double l, Background background) {
  return background == Background::Euclidean ? 2 * std::log(l) : 2 * std::log(std::sinh(0.5 * l));
}

// The light-like lift of the apex of face(g), from the lifts of tail(g) and head(g): the vector
// v_k = alpha v_i + beta v_j + gamma w (w Minkowski-orthogonal to both) with
// -<v_k, v_i> = l_ik^2 / 2, -<v_k, v_j> = l_jk^2 / 2, <v_k, v_k> = 0 and (v_i, v_j, v_k) positively
// oriented, as the face is. Homogeneous: scaling v_i and v_j by one factor scales v_k by it.
Eigen::Vector3d develop_apex(const HalfedgeMesh& m, const EdgeData<double>& lambda, Index g, const Eigen::Vector3d& vi,
                             const Eigen::Vector3d& vj) {
  const double lij = lambda[HalfedgeMesh::edge(g)], ljk = lambda[HalfedgeMesh::edge(m.next(g))],
               lik = lambda[HalfedgeMesh::edge(m.prev(g))];
  // <v_i, v_j> = -l_ij^2 / 2 for the lifts, so beta = l_ik^2 / l_ij^2 and alpha = l_jk^2 / l_ij^2.
  const double alpha = std::exp(ljk - lij), beta = std::exp(lik - lij);
  const Eigen::Vector3d cross = vi.cross(vj);
  const Eigen::Vector3d w(cross.x(), cross.y(), -cross.z());
  const double gamma = std::sqrt(std::max(0.0, -2 * alpha * beta * minkowski(vi, vj) / minkowski(w, w)));
  return alpha * vi + beta * vj + gamma * w;
}

// One input edge's sleeve: for each crossing, the lifts of the crossed halfedge's tail and head,
// each scaled by one common factor per face (the development rescales as it goes); vb's factor
// against the first face's is e^{-vb_log_scale}.
struct Sleeve {
  Eigen::Vector3d va, vb;
  double vb_log_scale = 0;
  std::vector<Eigen::Vector3d> tail, head;
};

Sleeve develop_sleeve(const HalfedgeMesh& m, const EdgeData<double>& lambda, const EdgeRoute& route) {
  Sleeve s;
  Index hs[3] = {route.start, m.next(route.start), m.prev(route.start)};
  const double l = std::exp(0.5 * lambda[HalfedgeMesh::edge(route.start)]);
  Eigen::Vector3d vs[3] = {0.5 * l * Eigen::Vector3d(1, 0, 1), 0.5 * l * Eigen::Vector3d(-1, 0, 1), {}};
  vs[2] = develop_apex(m, lambda, hs[0], vs[0], vs[1]);
  s.va = vs[0];
  double scale = 0;
  auto find = [&](Index g) -> int {
    for (int k = 0; k < 3; ++k)
      if (hs[k] == g) return k;
    throw std::logic_error("common refinement: a route leaves its face through a halfedge not its own");
  };
  for (Index c : route.crossed) {
    const int k = find(c);
    const Eigen::Vector3d vt = vs[k], vh = vs[(k + 1) % 3];
    s.tail.push_back(vt), s.head.push_back(vh);
    const Index g = HalfedgeMesh::twin(c);
    hs[0] = g, hs[1] = m.next(g), hs[2] = m.prev(g);
    vs[0] = vh, vs[1] = vt, vs[2] = develop_apex(m, lambda, g, vh, vt);
    // Keep the lifts near unit size; a common factor changes no projective quantity.
    const double norm = std::max({vs[0].norm(), vs[1].norm(), vs[2].norm()});
    for (auto& v : vs) v /= norm;
    scale += std::log(norm);
  }
  s.vb = vs[find(route.end)];
  s.vb_log_scale = scale;
  return s;
}

// Positions of one T' face's points in its own final frame: plane points (x, y, 1) or hyperboloid
// points, its first halfedge's tail at the origin, its head on the positive x axis.
struct FaceFrame {
  Eigen::Vector3d x[3];
  Background background;
  Eigen::Vector3d on_side(int side, double tau) const {
    const Eigen::Vector3d p = (1 - tau) * x[side] + tau * x[(side + 1) % 3];
    if (background == Background::Euclidean) return p;
    return p / std::sqrt(-minkowski(p, p));
  }
  double distance(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
    const Eigen::Vector3d d = p - q;
    if (background == Background::Euclidean) return std::hypot(d.x(), d.y());
    // The Minkowski chord 2 sinh(r / 2): exact for short distances, where acosh is not.
    return 2 * std::asinh(0.5 * std::sqrt(std::max(0.0, minkowski(d, d))));
  }
};

FaceFrame face_frame(const HalfedgeMesh& m, const EdgeData<double>& l, Index f, Background background) {
  const Index g0 = m.face_halfedge(f), g1 = m.next(g0), g2 = m.next(g1);
  const double a = l[HalfedgeMesh::edge(g0)], c = l[HalfedgeMesh::edge(g2)];
  // The corner at tail(g0), opposite g1.
  const double angle = corner_angle_from_lengths(l[HalfedgeMesh::edge(g1)], c, a, background);
  FaceFrame frame;
  frame.background = background;
  if (background == Background::Euclidean) {
    frame.x[0] = {0, 0, 1}, frame.x[1] = {a, 0, 1}, frame.x[2] = {c * std::cos(angle), c * std::sin(angle), 1};
  } else {
    frame.x[0] = {0, 0, 1}, frame.x[1] = {std::sinh(a), 0, std::cosh(a)};
    frame.x[2] = {std::sinh(c) * std::cos(angle), std::sinh(c) * std::sin(angle), std::cosh(c)};
  }
  return frame;
}

}  // namespace

std::vector<EdgeRoute> track_edge_routes(const HalfedgeMesh& input, const std::vector<EdgeFlip>& flips) {
  HalfedgeMesh m = input;
  std::vector<EdgeRoute> routes(static_cast<std::size_t>(input.edge_count()));
  // visiting[f]: routes that passed through face f when last rewritten (entries go stale; a route
  // no longer through the quadrilateral is left unchanged by its rewrite).
  std::vector<std::vector<Index>> visiting(static_cast<std::size_t>(input.face_count()));
  for (Index e = 0; e < input.edge_count(); ++e) {
    routes[std::size_t(e)].coincident = HalfedgeMesh::edge_halfedge(e);
    for (Index g : {2 * e, 2 * e + 1})
      if (!m.is_boundary_halfedge(g)) visiting[std::size_t(m.face(g))].push_back(e);
  }
  std::vector<Index> users;
  for (const EdgeFlip& flip : flips) {
    const Index h = HalfedgeMesh::edge_halfedge(flip.edge), t = HalfedgeMesh::twin(h);
    const FlipQuadrilateral q{h, t, m.next(h), m.prev(h), m.next(t), m.prev(t), m.face(h), m.face(t)};
    if (q.hn != flip.next || q.hp != flip.prev)
      throw std::logic_error("common refinement: the flip log does not replay on the input");
    users = visiting[std::size_t(q.f1)];
    users.insert(users.end(), visiting[std::size_t(q.f2)].begin(), visiting[std::size_t(q.f2)].end());
    std::sort(users.begin(), users.end());
    users.erase(std::unique(users.begin(), users.end()), users.end());
    for (Index r : users) rewrite_route(m, q, routes[std::size_t(r)]);
    if (!m.flip_edge(flip.edge, /*allow_self_folded=*/true))
      throw std::logic_error("common refinement: a logged flip cannot be replayed");
    // Rebuild the two faces' lists: each user that passes through them now, or lies on a side.
    auto& l1 = visiting[std::size_t(q.f1)];
    auto& l2 = visiting[std::size_t(q.f2)];
    l1.clear(), l2.clear();
    for (Index r : users) {
      const EdgeRoute& route = routes[std::size_t(r)];
      bool in1 = false, in2 = false;
      if (route.coincident != kInvalidIndex) {
        for (Index g : {route.coincident, HalfedgeMesh::twin(route.coincident)})
          in1 |= m.face(g) == q.f1, in2 |= m.face(g) == q.f2;
      } else {
        Index face = m.face(route.start);
        in1 |= face == q.f1, in2 |= face == q.f2;
        for (Index c : route.crossed) {
          face = m.face(HalfedgeMesh::twin(c));
          in1 |= face == q.f1, in2 |= face == q.f2;
        }
      }
      if (in1) l1.push_back(r);
      if (in2) l2.push_back(r);
    }
  }
  return routes;
}

CommonRefinement common_refinement(const HalfedgeMesh& input, const HalfedgeMesh& triangulation,
                                   const EdgeData<double>& lengths, Background background,
                                   const std::vector<EdgeFlip>& flips, const EdgeData<double>& input_lengths,
                                   const VertexData<double>& u, double curvature_tolerance) {
  CommonRefinement result;
  const HalfedgeMesh& m = triangulation;
  Stopwatch clock;
  const std::vector<EdgeRoute> routes = track_edge_routes(input, flips);
  result.tracking_seconds = clock.seconds();
  clock.restart();
  auto fail = [&result](std::string reason) -> CommonRefinement& {
    result.valid = false;
    result.reason = std::move(reason);
    return result;
  };

  EdgeData<double> lambda(m);
  for (Index e = 0; e < m.edge_count(); ++e) lambda[e] = log_length(lengths[e], background);

  // Crossings, per route in order, and per T' edge.
  const Index edges = input.edge_count();
  std::vector<Index> first_crossing(std::size_t(edges) + 1, 0);
  for (Index e = 0; e < edges; ++e) {
    first_crossing[std::size_t(e) + 1] = first_crossing[std::size_t(e)] + Index(routes[std::size_t(e)].crossed.size());
    result.longest_route = std::max(result.longest_route, Index(routes[std::size_t(e)].crossed.size()));
    result.coincident_edges += routes[std::size_t(e)].coincident != kInvalidIndex;
  }
  result.crossings.resize(std::size_t(first_crossing.back()));
  std::vector<char> bad(std::size_t(edges), 0);
#pragma omp parallel for schedule(dynamic, 64)
  for (Index e = 0; e < edges; ++e) {
    const EdgeRoute& route = routes[std::size_t(e)];
    const Index a = input.tail(2 * e), b = input.head(2 * e);
    if (route.coincident != kInvalidIndex) {
      if (m.tail(route.coincident) != a || m.head(route.coincident) != b) bad[std::size_t(e)] = 1;
      continue;
    }
    if (m.tail(route.start) != a || m.tail(route.end) != b) {
      bad[std::size_t(e)] = 1;
      continue;
    }
    Sleeve s;
    try {
      s = develop_sleeve(m, lambda, route);
    } catch (const std::logic_error&) {
      bad[std::size_t(e)] = 1;
      continue;
    }
    const Eigen::Vector3d n = s.va.cross(s.vb).normalized();
    for (std::size_t k = 0; k < route.crossed.size(); ++k) {
      const double nt = n.dot(s.tail[k]), nh = n.dot(s.head[k]);
      double t = nt / (nt - nh);
      if (!(nt * nh < 0) || !(t > 0 && t < 1)) bad[std::size_t(e)] = 1;
      const Eigen::Vector3d x = (1 - t) * s.tail[k] + t * s.head[k];
      // x = alpha v_a + beta v_b; in the input's decoration the lifts are e^{-u/2} v, so the
      // input-chord parameter is s = 1 / (1 + e^{(u_a - u_b)/2} alpha / beta), here in logs.
      const double ratio = minkowski(x, s.vb) / minkowski(x, s.va);  // (alpha / beta) e^{-L_b}
      const double log_alpha_over_beta = std::log(std::abs(ratio)) + s.vb_log_scale;
      const double sa = 1 / (1 + std::exp(0.5 * (u[a] - u[b]) + log_alpha_over_beta));
      const Index c = route.crossed[k];
      RefinementCrossing& rc = result.crossings[std::size_t(first_crossing[std::size_t(e)]) + k];
      rc.input_edge = e;
      rc.final_edge = HalfedgeMesh::edge(c);
      rc.t = c % 2 == 0 ? t : 1 - t;
      rc.s = sa;
      if (!(ratio > 0)) bad[std::size_t(e)] = 1;
    }
  }
  for (Index e = 0; e < edges; ++e)
    if (bad[std::size_t(e)])
      return fail(
          "input edge " + std::to_string(e) +
          " does not join its ends or cross its T' edges inside them when developed (tracking or rounding failed)");

  // Order the crossings along each T' edge (halfedge 2e).
  std::vector<std::vector<Index>> along(static_cast<std::size_t>(m.edge_count()));
  for (Index x = 0; x < Index(result.crossings.size()); ++x)
    along[std::size_t(result.crossings[x].final_edge)].push_back(x);
  std::vector<Index> position(result.crossings.size(), 0);
  for (Index e = 0; e < m.edge_count(); ++e) {
    auto& list = along[std::size_t(e)];
    std::sort(list.begin(), list.end(),
              [&](Index x, Index y) { return result.crossings[x].t < result.crossings[y].t; });
    for (std::size_t k = 0; k < list.size(); ++k) {
      position[std::size_t(list[k])] = Index(k);
      if (k > 0 && !(result.crossings[list[k]].t > result.crossings[list[k - 1]].t))
        return fail("input edges " + std::to_string(result.crossings[list[k]].input_edge) + " and " +
                    std::to_string(result.crossings[list[k - 1]].input_edge) + " cross T' edge " + std::to_string(e) +
                    " at one point");
    }
  }
  // The input halfedge a T' halfedge coincides with, if any.
  std::vector<Index> coincides(static_cast<std::size_t>(m.halfedge_count()), kInvalidIndex);
  for (Index e = 0; e < edges; ++e) {
    const Index g = routes[std::size_t(e)].coincident;
    if (g == kInvalidIndex) continue;
    coincides[std::size_t(g)] = 2 * e, coincides[std::size_t(HalfedgeMesh::twin(g))] = 2 * e + 1;
  }

  // Each T' face as a convex polygon: its corners and the crossings on its sides, counter-clockwise.
  const Index faces = m.face_count();
  std::vector<std::array<Index, 4>> base(static_cast<std::size_t>(faces));  // polygon index of each corner; [3] = size
  for (Index f = 0; f < faces; ++f) {
    Index g = m.face_halfedge(f), at = 0;
    for (int k = 0; k < 3; ++k, g = m.next(g)) {
      base[std::size_t(f)][k] = at;
      at += 1 + Index(along[std::size_t(HalfedgeMesh::edge(g))].size());
    }
    base[std::size_t(f)][3] = at;
  }
  auto side_of = [&](Index f, Index g) -> int {
    Index h = m.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = m.next(h))
      if (h == g) return k;
    throw std::logic_error("common refinement: a halfedge is not its face's");
  };
  auto crossing_point = [&](Index f, Index g, Index x) -> Index {
    const Index count = Index(along[std::size_t(HalfedgeMesh::edge(g))].size()), k = position[std::size_t(x)];
    return base[std::size_t(f)][side_of(f, g)] + 1 + (g % 2 == 0 ? k : count - 1 - k);
  };

  // Chords: each route's segment in each face it passes, with its refinement edge id.
  struct Chord {
    Index from, to, input_edge, id;
  };
  std::vector<std::vector<Chord>> chords(static_cast<std::size_t>(faces));
  std::vector<Index> sub_offset(static_cast<std::size_t>(m.edge_count()) + 1, 0);
  for (Index e = 0; e < m.edge_count(); ++e)
    sub_offset[std::size_t(e) + 1] = sub_offset[std::size_t(e)] + 1 + Index(along[std::size_t(e)].size());
  Index next_id = sub_offset.back();
  for (Index e = 0; e < edges; ++e) {
    const EdgeRoute& route = routes[std::size_t(e)];
    if (route.coincident != kInvalidIndex) continue;
    const Index x0 = first_crossing[std::size_t(e)];
    for (std::size_t k = 0; k <= route.crossed.size(); ++k) {
      const Index in = k == 0 ? route.start : HalfedgeMesh::twin(route.crossed[k - 1]);
      const Index f = m.face(in);
      const Index from = k == 0 ? base[std::size_t(f)][side_of(f, in)] : crossing_point(f, in, x0 + Index(k) - 1);
      const Index to = k == route.crossed.size() ? base[std::size_t(f)][side_of(f, route.end)]
                                                 : crossing_point(f, route.crossed[k], x0 + Index(k));
      chords[std::size_t(f)].push_back({from, to, e, next_id++});
    }
  }

  // Pieces: the faces of each polygon cut by its chords (they do not cross), traced with the face
  // on the left: arriving at v from u, leave to the neighbour with the largest counter-clockwise
  // offset below u's. Each piece is fanned from its first point.
  std::vector<Triangle> triangles;
  std::vector<Index> corner_edge;     // per corner: its refinement edge id
  std::vector<double> corner_length;  // per corner: the length of its edge
  const Index n_vertices = input.vertex_count();
  for (Index f = 0; f < faces; ++f) {
    const Index size = base[std::size_t(f)][3];
    const FaceFrame frame = face_frame(m, lengths, f, background);
    // Per polygon point: its refinement vertex and its position in the frame.
    std::vector<Index> vertex(static_cast<std::size_t>(size));
    std::vector<Eigen::Vector3d> point(static_cast<std::size_t>(size));
    std::vector<Index> side_halfedge(static_cast<std::size_t>(size));
    Index g = m.face_halfedge(f);
    for (int k = 0; k < 3; ++k, g = m.next(g)) {
      const Index b = base[std::size_t(f)][k];
      vertex[std::size_t(b)] = m.tail(g), point[std::size_t(b)] = frame.x[k], side_halfedge[std::size_t(b)] = g;
      const auto& list = along[std::size_t(HalfedgeMesh::edge(g))];
      const Index count = Index(list.size());
      for (Index j = 0; j < count; ++j) {
        const Index x = list[std::size_t(g % 2 == 0 ? j : count - 1 - j)];
        const double t = result.crossings[std::size_t(x)].t;
        vertex[std::size_t(b + 1 + j)] = n_vertices + x;
        point[std::size_t(b + 1 + j)] = frame.on_side(k, g % 2 == 0 ? t : 1 - t);
        side_halfedge[std::size_t(b + 1 + j)] = g;
      }
    }
    // Outgoing steps per point: the boundary step to the next point (chord -1), and chords.
    struct Step {
      Index to, chord;  // chord: index into chords[f] or -1
      bool forward;     // along the chord's input edge direction
    };
    std::vector<std::vector<Step>> out(static_cast<std::size_t>(size));
    for (Index p = 0; p < size; ++p) out[std::size_t(p)].push_back({(p + 1) % size, -1, true});
    const auto& face_chords = chords[std::size_t(f)];
    for (Index c = 0; c < Index(face_chords.size()); ++c) {
      out[std::size_t(face_chords[c].from)].push_back({face_chords[c].to, c, true});
      out[std::size_t(face_chords[c].to)].push_back({face_chords[c].from, c, false});
    }
    std::vector<std::vector<char>> used(static_cast<std::size_t>(size));
    for (Index p = 0; p < size; ++p) used[std::size_t(p)].assign(out[std::size_t(p)].size(), 0);
    auto offset = [size](Index from, Index to) { return ((to - from) % size + size) % size; };
    for (Index p0 = 0; p0 < size; ++p0)
      for (std::size_t s0 = 0; s0 < out[std::size_t(p0)].size(); ++s0) {
        if (used[std::size_t(p0)][s0]) continue;
        // Trace the piece left of step s0 at p0.
        std::vector<Index> cycle;
        std::vector<Index> step_id;  // refinement edge id of each step
        Index label = kInvalidIndex;
        Index p = p0;
        std::size_t s = s0;
        for (int guard = 0;; ++guard) {
          if (guard > size + Index(face_chords.size()) + 2)
            throw std::logic_error("common refinement: a piece does not close");
          used[std::size_t(p)][s] = 1;
          const Step& st = out[std::size_t(p)][s];
          cycle.push_back(p);
          Index here = kInvalidIndex;
          if (st.chord >= 0) {
            const Chord& ch = face_chords[std::size_t(st.chord)];
            step_id.push_back(ch.id);
            here = input.face(st.forward ? 2 * ch.input_edge : 2 * ch.input_edge + 1);
          } else {
            const Index side = side_halfedge[std::size_t(p)];
            const Index j = p - base[std::size_t(f)][side_of(f, side)];
            const Index count = Index(along[std::size_t(HalfedgeMesh::edge(side))].size());
            step_id.push_back(sub_offset[std::size_t(HalfedgeMesh::edge(side))] + (side % 2 == 0 ? j : count - j));
            if (coincides[std::size_t(side)] != kInvalidIndex) here = input.face(coincides[std::size_t(side)]);
          }
          if (here != kInvalidIndex) {
            if (label != kInvalidIndex && label != here)
              return fail("a piece of T' face " + std::to_string(f) + " lies in input faces " + std::to_string(label) +
                          " and " + std::to_string(here));
            label = here;
          }
          // The next step at st.to.
          const Index v = st.to, back = offset(v, p);
          std::size_t best = out[std::size_t(v)].size();
          Index best_offset = -1;
          for (std::size_t k = 0; k < out[std::size_t(v)].size(); ++k) {
            const Index o = offset(v, out[std::size_t(v)][k].to);
            if (o < back && o > best_offset) best = k, best_offset = o;
          }
          if (best == out[std::size_t(v)].size()) throw std::logic_error("common refinement: a piece has no way on");
          p = v, s = best;
          if (p == p0 && s == s0) break;
        }
        if (label == kInvalidIndex) return fail("a piece of T' face " + std::to_string(f) + " touches no input edge");
        ++result.pieces;
        const std::size_t len = cycle.size();
        for (std::size_t k = 1; k + 1 < len; ++k) {
          const Index corners[3] = {cycle[0], cycle[k], cycle[k + 1]};
          triangles.push_back(
              {vertex[std::size_t(corners[0])], vertex[std::size_t(corners[1])], vertex[std::size_t(corners[2])]});
          const Index inner_prev = k == 1 ? step_id[0] : next_id - 1;
          const Index inner_next = k + 2 == len ? step_id[len - 1] : next_id++;
          corner_edge.push_back(inner_prev), corner_edge.push_back(step_id[k]), corner_edge.push_back(inner_next);
          for (int c = 0; c < 3; ++c)
            corner_length.push_back(
                frame.distance(point[std::size_t(corners[c])], point[std::size_t(corners[(c + 1) % 3])]));
          result.input_face.push_back(label);
          result.final_face.push_back(f);
        }
      }
  }

  // Glue corners sharing a refinement edge.
  std::vector<Index> first(std::size_t(next_id), kInvalidIndex), corner_twin(corner_edge.size(), kInvalidIndex);
  for (Index c = 0; c < Index(corner_edge.size()); ++c) {
    Index& other = first[std::size_t(corner_edge[std::size_t(c)])];
    if (other == kInvalidIndex) {
      other = c;
    } else {
      corner_twin[std::size_t(c)] = other, corner_twin[std::size_t(other)] = c;
    }
  }
  // A piece of a T' boundary edge (a surface with boundary: the punctured disk at genus 0) has
  // one side; any other edge with one side means the pieces do not close up.
  auto on_final_boundary = [&](Index id) {
    if (id >= sub_offset.back()) return false;  // a chord or a fan diagonal
    const Index e = Index(std::upper_bound(sub_offset.begin(), sub_offset.end(), id) - sub_offset.begin()) - 1;
    return m.is_boundary_edge(e);
  };
  for (Index c = 0; c < Index(corner_twin.size()); ++c)
    if (corner_twin[std::size_t(c)] == kInvalidIndex && !on_final_boundary(corner_edge[std::size_t(c)]))
      return fail("refinement edge " + std::to_string(corner_edge[std::size_t(c)]) + " has one side only");
  result.input_vertices = n_vertices;
  result.mesh = HalfedgeMesh::from_glued_corners(triangles, n_vertices + Index(result.crossings.size()), corner_twin);
  // from_glued_corners makes face f's halfedges its corners 3f, 3f+1, 3f+2. The two sides of an
  // edge were measured in different frames and agree to rounding: keep their mean.
  auto glue_lengths = [&](const std::vector<double>& per_corner, EdgeData<double>& edge_lengths, double& mismatch) {
    edge_lengths = EdgeData<double>(result.mesh, 0.0);
    for (Index f = 0; f < result.mesh.face_count(); ++f) {
      Index h = result.mesh.face_halfedge(f);
      for (int k = 0; k < 3; ++k, h = result.mesh.next(h)) {
        const double l = per_corner[std::size_t(3 * f + k)];
        edge_lengths[HalfedgeMesh::edge(h)] += result.mesh.is_boundary_edge(HalfedgeMesh::edge(h)) ? l : 0.5 * l;
        if (h % 2 == 1) {
          const double other = per_corner[std::size_t(corner_twin[std::size_t(3 * f + k)])];
          mismatch = std::max(mismatch, std::abs(l - other) / std::max(l, other));
        }
      }
    }
  };
  glue_lengths(corner_length, result.lengths, result.max_length_mismatch);
  result.shortest_edge = *std::min_element(result.lengths.values.begin(), result.lengths.values.end());
  result.longest_edge = *std::max_element(result.lengths.values.begin(), result.lengths.values.end());

  // The input metric: each refinement triangle's corners on its input face's boundary (an input
  // vertex, or a crossing at s along one of its sides), in that face's Euclidean frame.
  std::vector<double> input_corner_length(corner_length.size());
  for (Index f = 0; f < Index(triangles.size()); ++f) {
    const Index face = result.input_face[std::size_t(f)];
    const Index g0 = input.face_halfedge(face);
    const Index sides[3] = {g0, input.next(g0), input.prev(g0)};
    const double a = input_lengths[HalfedgeMesh::edge(sides[0])], c = input_lengths[HalfedgeMesh::edge(sides[2])];
    const double angle = corner_angle_from_lengths(input_lengths[HalfedgeMesh::edge(sides[1])], c, a);
    const Eigen::Vector2d q[3] = {{0, 0}, {a, 0}, {c * std::cos(angle), c * std::sin(angle)}};
    Eigen::Vector2d p[3];
    for (int k = 0; k < 3; ++k) {
      const Index v = triangles[std::size_t(f)][k];
      int found = -1;
      if (v < n_vertices) {
        for (int j = 0; j < 3; ++j)
          if (input.tail(sides[j]) == v) found = j, p[k] = q[j];
      } else {
        const RefinementCrossing& x = result.crossings[std::size_t(v - n_vertices)];
        for (int j = 0; j < 3; ++j)
          if (HalfedgeMesh::edge(sides[j]) == x.input_edge) {
            const double tau = sides[j] % 2 == 0 ? x.s : 1 - x.s;
            found = j, p[k] = (1 - tau) * q[j] + tau * q[(j + 1) % 3];
          }
      }
      if (found < 0)
        return fail("refinement vertex " + std::to_string(v) + " is not on its input face " + std::to_string(face));
    }
    for (int k = 0; k < 3; ++k) input_corner_length[std::size_t(3 * f + k)] = (p[(k + 1) % 3] - p[k]).norm();
  }
  glue_lengths(input_corner_length, result.input_lengths, result.max_input_length_mismatch);

  VertexData<double> angle_sum(result.mesh, 0.0);
  for (Index f = 0; f < result.mesh.face_count(); ++f) {
    const Index h0 = result.mesh.face_halfedge(f), h1 = result.mesh.next(h0), h2 = result.mesh.next(h1);
    const double a = result.lengths[HalfedgeMesh::edge(h1)], b = result.lengths[HalfedgeMesh::edge(h2)],
                 c = result.lengths[HalfedgeMesh::edge(h0)];
    const auto angles = corner_angles_from_lengths(a, b, c, background);
    angle_sum[result.mesh.tail(h0)] += angles[0], angle_sum[result.mesh.tail(h1)] += angles[1],
        angle_sum[result.mesh.tail(h2)] += angles[2];
    result.area += triangle_area_from_lengths(a, b, c, background);
  }
  for (Index v = 0; v < result.mesh.vertex_count(); ++v)
    if (!result.mesh.is_boundary_vertex(v))
      result.max_curvature_error = std::max(result.max_curvature_error, std::abs(2 * std::numbers::pi - angle_sum[v]));
  result.geometry_seconds = clock.seconds();
  if (!(result.max_curvature_error <= curvature_tolerance * 2 * std::numbers::pi))
    return fail("the common refinement has an angle-sum defect of " + std::to_string(result.max_curvature_error) +
                " rad");
  result.valid = true;
  return result;
}

Outcome CommonRefinement::outcome() const {
  return valid ? Outcome::success() : Outcome::failure(Status::Failed, "the common refinement failed: " + reason);
}

std::vector<Vec3> common_refinement_positions(const CommonRefinement& r, const HalfedgeMesh& input,
                                              const std::vector<Vec3>& input_positions) {
  std::vector<Vec3> positions(input_positions.begin(), input_positions.begin() + r.input_vertices);
  positions.reserve(positions.size() + r.crossings.size());
  for (const RefinementCrossing& x : r.crossings)
    positions.push_back((1 - x.s) * input_positions[std::size_t(input.tail(2 * x.input_edge))] +
                        x.s * input_positions[std::size_t(input.head(2 * x.input_edge))]);
  return positions;
}

}  // namespace erlangen
