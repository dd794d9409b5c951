#include "erlangen/mesh/halfedge_mesh.hpp"

#include "erlangen/core/error.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace erlangen {

namespace {

std::string edge_name(Index a, Index b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

}  // namespace

HalfedgeMesh HalfedgeMesh::from_triangles(const std::vector<Triangle>& triangles, Index vertex_count) {
  const Index corner_count = 3 * Index(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= vertex_count)
        throw TopologyError("face " + std::to_string(f) + " uses vertex " + std::to_string(t[k]) + " out of range 0.." +
                            std::to_string(vertex_count - 1));
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      throw TopologyError("face " + std::to_string(f) + " repeats a vertex");
  }

  // Group the corners' directed edges by their smaller endpoint (a counting sort, linear time),
  // then by the larger one within each small bucket.
  auto corner_tail = [&](Index c) { return triangles[c / 3][c % 3]; };
  auto corner_head = [&](Index c) { return triangles[c / 3][(c % 3 + 1) % 3]; };
  std::vector<Index> bucket_start(vertex_count + 1, 0);
  for (Index c = 0; c < corner_count; ++c) ++bucket_start[std::min(corner_tail(c), corner_head(c)) + 1];
  for (Index v = 0; v < vertex_count; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<Index> order(corner_count);
  {
    std::vector<Index> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (Index c = 0; c < corner_count; ++c) order[fill[std::min(corner_tail(c), corner_head(c))]++] = c;
  }

  std::vector<Index> corner_twin(corner_count, kInvalidIndex);
  for (Index v = 0; v < vertex_count; ++v) {
    auto first = order.begin() + bucket_start[v];
    auto last = order.begin() + bucket_start[v + 1];
    std::sort(first, last, [&](Index x, Index y) {
      return std::max(corner_tail(x), corner_head(x)) < std::max(corner_tail(y), corner_head(y));
    });
    for (auto it = first; it != last;) {
      const Index other = std::max(corner_tail(*it), corner_head(*it));
      auto group_end = it;
      while (group_end != last && std::max(corner_tail(*group_end), corner_head(*group_end)) == other) ++group_end;
      const auto size = group_end - it;
      if (size > 2)
        throw TopologyError("non-manifold edge " + edge_name(v, other) + ": " + std::to_string(size) +
                            " faces share it");
      if (size == 2) {
        const Index c0 = *it, c1 = *(it + 1);
        if (corner_tail(c1) == corner_tail(c0))
          throw TopologyError("faces " + std::to_string(c0 / 3) + " and " + std::to_string(c1 / 3) +
                              " are oriented inconsistently across edge " + edge_name(v, other));
        corner_twin[c0] = c1, corner_twin[c1] = c0;
      }
      it = group_end;
    }
  }
  return from_glued_corners(triangles, vertex_count, corner_twin);
}

HalfedgeMesh HalfedgeMesh::from_glued_corners(const std::vector<Triangle>& triangles, Index vertex_count,
                                              const std::vector<Index>& corner_twin) {
  const Index corner_count = 3 * Index(triangles.size());
  auto corner_tail = [&](Index c) { return triangles[c / 3][c % 3]; };
  auto corner_head = [&](Index c) { return triangles[c / 3][(c % 3 + 1) % 3]; };
  HalfedgeMesh mesh;
  std::vector<Index> corner_halfedge(corner_count, kInvalidIndex);
  mesh.halfedge_vertex_.reserve(corner_count + corner_count / 8 + 8);
  for (Index c = 0; c < corner_count; ++c) {
    const Index t = corner_twin[c];
    if (t != kInvalidIndex && t < c) continue;  // created with its twin
    if (t != kInvalidIndex && (t >= corner_count || corner_twin[t] != c || corner_tail(t) != corner_head(c) ||
                               corner_head(t) != corner_tail(c)))
      throw TopologyError("corner gluing of faces " + std::to_string(c / 3) + " and " + std::to_string(t / 3) +
                          " is not an orientation-reversing pairing of the same edge");
    const Index e = Index(mesh.halfedge_vertex_.size() / 2);
    corner_halfedge[c] = 2 * e;
    mesh.halfedge_vertex_.push_back(corner_tail(c));
    mesh.halfedge_vertex_.push_back(corner_head(c));
    if (t != kInvalidIndex) corner_halfedge[t] = 2 * e + 1;
  }

  const Index halfedge_count = Index(mesh.halfedge_vertex_.size());
  mesh.halfedge_next_.assign(halfedge_count, kInvalidIndex);
  mesh.halfedge_prev_.assign(halfedge_count, kInvalidIndex);
  mesh.halfedge_face_.assign(halfedge_count, kInvalidIndex);
  mesh.face_halfedge_.resize(triangles.size());
  for (Index f = 0; f < Index(triangles.size()); ++f)
    mesh.set_face(f, corner_halfedge[3 * f], corner_halfedge[3 * f + 1], corner_halfedge[3 * f + 2]);

  // Link the boundary halfedges around their loops: the successor of boundary halfedge b -> a is
  // the unique boundary halfedge leaving a.
  std::vector<Index> boundary_out(vertex_count, kInvalidIndex);
  for (Index h = 0; h < halfedge_count; ++h) {
    if (mesh.halfedge_face_[h] != kInvalidIndex) continue;
    const Index v = mesh.halfedge_vertex_[h];
    if (boundary_out[v] != kInvalidIndex)
      throw TopologyError("non-manifold vertex " + std::to_string(v) +
                          ": the boundary passes through it more than once");
    boundary_out[v] = h;
  }
  for (Index h = 0; h < halfedge_count; ++h) {
    if (mesh.halfedge_face_[h] != kInvalidIndex) continue;
    const Index n = boundary_out[mesh.head(h)];
    mesh.halfedge_next_[h] = n;
    mesh.halfedge_prev_[n] = h;
  }

  std::vector<Index> outgoing_count(vertex_count, 0);
  mesh.vertex_halfedge_.assign(vertex_count, kInvalidIndex);
  for (Index h = 0; h < halfedge_count; ++h) {
    const Index v = mesh.halfedge_vertex_[h];
    ++outgoing_count[v];
    if (mesh.vertex_halfedge_[v] == kInvalidIndex) mesh.vertex_halfedge_[v] = h;
  }
  for (Index v = 0; v < vertex_count; ++v) {
    if (mesh.vertex_halfedge_[v] == kInvalidIndex)
      throw TopologyError("vertex " + std::to_string(v) + " is not used by any face");
    if (boundary_out[v] != kInvalidIndex) mesh.vertex_halfedge_[v] = mesh.next_outgoing(boundary_out[v]);
    if (mesh.degree(v) != outgoing_count[v])
      throw TopologyError("non-manifold vertex " + std::to_string(v) + ": its faces form more than one fan");
  }
  mesh.rebuild_boundary_loops();
  return mesh;
}

void HalfedgeMesh::set_face(Index f, Index h0, Index h1, Index h2) {
  halfedge_next_[h0] = h1, halfedge_next_[h1] = h2, halfedge_next_[h2] = h0;
  halfedge_prev_[h1] = h0, halfedge_prev_[h2] = h1, halfedge_prev_[h0] = h2;
  halfedge_face_[h0] = halfedge_face_[h1] = halfedge_face_[h2] = f;
  face_halfedge_[f] = h0;
}

void HalfedgeMesh::rebuild_boundary_loops() {
  boundary_loop_halfedge_.clear();
  std::vector<char> seen(halfedge_count(), 0);
  for (Index h = 0; h < halfedge_count(); ++h) {
    if (!is_boundary_halfedge(h) || seen[h]) continue;
    boundary_loop_halfedge_.push_back(h);
    for (Index g = h; !seen[g]; g = next(g)) seen[g] = 1;
  }
}

Index HalfedgeMesh::degree(Index v) const {
  Index count = 0;
  const Index start = vertex_halfedge_[v];
  Index h = start;
  do {
    ++count;
    h = next_outgoing(h);
  } while (h != start && count <= halfedge_count());
  return count;
}

std::vector<Triangle> HalfedgeMesh::triangles() const {
  std::vector<Triangle> result(face_count());
  for (Index f = 0; f < face_count(); ++f) result[f] = face_vertices(f);
  return result;
}

void HalfedgeMesh::reset_vertex_halfedge(Index v, Index any_outgoing) {
  Index h = any_outgoing;
  do {
    if (is_boundary_halfedge(h)) {
      vertex_halfedge_[v] = next_outgoing(h);
      return;
    }
    h = next_outgoing(h);
  } while (h != any_outgoing);
  vertex_halfedge_[v] = any_outgoing;
}

Index HalfedgeMesh::new_edge() {
  const Index e = edge_count();
  for (auto* array : {&halfedge_next_, &halfedge_prev_, &halfedge_vertex_, &halfedge_face_}) {
    array->push_back(kInvalidIndex);
    array->push_back(kInvalidIndex);
  }
  return e;
}

bool HalfedgeMesh::flip_edge(Index e, bool allow_self_folded) {
  const Index h = 2 * e, t = 2 * e + 1;
  if (is_boundary_halfedge(h) || is_boundary_halfedge(t) || face(h) == face(t)) return false;
  const Index hn = next(h), hp = prev(h), tn = next(t), tp = prev(t);
  const Index a = tail(h), b = tail(t), c = tail(hp), d = tail(tp);
  if (!allow_self_folded && (degree(a) <= 2 || degree(b) <= 2)) return false;
  const Index f1 = face(h), f2 = face(t);
  // Quadrilateral a -> d -> b -> c; the new diagonal runs d -> c (h) and c -> d (t).
  halfedge_vertex_[h] = d;
  halfedge_vertex_[t] = c;
  set_face(f1, h, hp, tn);
  set_face(f2, t, tp, hn);
  reset_vertex_halfedge(a, tn);
  reset_vertex_halfedge(b, hn);
  reset_vertex_halfedge(c, t);
  reset_vertex_halfedge(d, h);
  return true;
}

Index HalfedgeMesh::split_edge(Index e) {
  // Let h be an interior halfedge of e: h = a -> b in face (a, b, c); t = b -> a, in face (b, a, d)
  // unless e is a boundary edge.
  Index h = 2 * e, t = 2 * e + 1;
  if (is_boundary_halfedge(h)) std::swap(h, t);
  const bool boundary = is_boundary_halfedge(t);
  const Index a = tail(h), b = tail(t);
  const Index hn = next(h), hp = prev(h);
  const Index c = tail(hp);
  const Index f1 = face(h);

  const Index m = vertex_count();
  vertex_halfedge_.push_back(kInvalidIndex);
  const Index e_mb = new_edge(), e_mc = new_edge();
  const Index h1 = 2 * e_mb, t1 = 2 * e_mb + 1;   // m -> b, b -> m
  const Index n1 = 2 * e_mc, n1t = 2 * e_mc + 1;  // m -> c, c -> m
  halfedge_vertex_[h1] = m, halfedge_vertex_[t1] = b;
  halfedge_vertex_[n1] = m, halfedge_vertex_[n1t] = c;
  halfedge_vertex_[t] = m;  // t now runs m -> a

  const Index f3 = face_count();
  face_halfedge_.push_back(kInvalidIndex);
  set_face(f1, h, n1, hp);    // (a, m, c)
  set_face(f3, h1, hn, n1t);  // (m, b, c)

  if (boundary) {
    // The boundary loop ... -> t1 (b -> m) -> t (m -> a) -> ...
    const Index before = prev(t);
    halfedge_next_[before] = t1, halfedge_prev_[t1] = before;
    halfedge_next_[t1] = t, halfedge_prev_[t] = t1;
  } else {
    const Index tn = next(t), tp = prev(t);
    const Index d = tail(tp);
    const Index f2 = face(t);
    const Index e_md = new_edge();
    const Index n2 = 2 * e_md, n2t = 2 * e_md + 1;  // d -> m, m -> d
    halfedge_vertex_[n2] = d, halfedge_vertex_[n2t] = m;
    const Index f4 = face_count();
    face_halfedge_.push_back(kInvalidIndex);
    set_face(f2, t, tn, n2);    // (m, a, d)
    set_face(f4, t1, n2t, tp);  // (b, m, d)
    reset_vertex_halfedge(d, n2);
  }
  reset_vertex_halfedge(m, t);
  reset_vertex_halfedge(a, h);
  reset_vertex_halfedge(b, t1);
  reset_vertex_halfedge(c, n1t);
  if (boundary) rebuild_boundary_loops();
  return m;
}

void HalfedgeMesh::check_invariants() const {
  auto fail = [](const std::string& what) { throw std::logic_error("halfedge mesh: " + what); };
  for (Index h = 0; h < halfedge_count(); ++h) {
    if (next(h) < 0 || next(h) >= halfedge_count()) fail("next out of range at " + std::to_string(h));
    if (prev(next(h)) != h) fail("prev(next(h)) != h at " + std::to_string(h));
    if (tail(next(h)) != head(h)) fail("next does not start at head at " + std::to_string(h));
    if (face(next(h)) != face(h)) fail("next leaves the face at " + std::to_string(h));
    if (!is_boundary_halfedge(h) && next(next(next(h))) != h)
      fail("face of halfedge " + std::to_string(h) + " is not a triangle");
  }
  for (Index f = 0; f < face_count(); ++f)
    if (face(face_halfedge(f)) != f) fail("face_halfedge mismatch at face " + std::to_string(f));
  for (Index v = 0; v < vertex_count(); ++v) {
    const Index h = vertex_halfedge(v);
    if (tail(h) != v) fail("vertex_halfedge does not leave vertex " + std::to_string(v));
    if (is_boundary_halfedge(h)) fail("vertex_halfedge is a boundary halfedge at " + std::to_string(v));
  }
}

}  // namespace erlangen
