#include "canonical_basis_refiner.hpp"

#include "erlangen/mesh/surgery.hpp"
#include "tutte_chord.hpp"

#include <cmath>
#include <numeric>
#include <string>

namespace erlangen::basis_detail {

std::vector<Index> path_from_parents(const HalfedgeMesh& m, const std::vector<Index>& parent,
                                     const std::vector<char>& blocked, Index end, Index last) {
  std::vector<Index> path{last};
  for (Index v = end;;) {
    const Index h = parent[v];
    path.push_back(h);
    if (blocked[m.tail(h)]) break;
    v = m.tail(h);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Refiner::Refiner(const HalfedgeMesh& input, const EdgeData<double>& lengths) : input_(input) {
  r.mesh = input;
  r.lengths = lengths;
  r.input_face.resize(input.face_count());
  std::iota(r.input_face.begin(), r.input_face.end(), 0);
  r.input_point.resize(input.vertex_count());
  for (Index v = 0; v < input.vertex_count(); ++v) {
    SurfacePoint& p = r.input_point[v];
    p.input_vertex = v;
    p.face = input.face(input.vertex_halfedge(v));
    const Triangle t = input.face_vertices(p.face);
    for (int k = 0; k < 3; ++k) p.bary[k] = t[k] == v ? 1.0 : 0.0;
  }
  wall.assign(input.edge_count(), 0);
  blocked.assign(input.vertex_count(), 0);
}

Index Refiner::split(Index e, double s) {
  const HalfedgeMesh& m = r.mesh;
  const Index h = 2 * e, t = 2 * e + 1;
  const Index hn = m.next(h), hp = m.prev(h), tn = m.next(t), tp = m.prev(t);
  const Index a = m.tail(h), b = m.head(h);
  auto len = [&](Index g) { return r.lengths[HalfedgeMesh::edge(g)]; };
  const double l = r.lengths[e];
  auto stewart = [l, s](double to_a, double to_b) {
    return std::sqrt(std::max(0.0, (1 - s) * to_a * to_a + s * to_b * to_b - s * (1 - s) * l * l));
  };
  const double to_c = stewart(len(hp), len(hn));
  const double to_d = stewart(len(tn), len(tp));
  const Index f1 = r.input_face[m.face(h)], f2 = r.input_face[m.face(t)];
  const Index e0 = m.edge_count();
  const std::array<double, 3> ba = bary_in(r.input_point[a], f1), bb = bary_in(r.input_point[b], f1);

  const Index v = r.mesh.split_edge(e);
  r.lengths.values.resize(r.mesh.edge_count());
  r.lengths[e] = s * l;
  r.lengths[e0] = (1 - s) * l;
  r.lengths[e0 + 1] = to_c;
  r.lengths[e0 + 2] = to_d;
  r.input_face.push_back(f1);
  r.input_face.push_back(f2);
  wall.resize(r.mesh.edge_count(), 0);
  wall[e0] = wall[e];
  blocked.push_back(0);
  if (!corner.empty()) {
    // split_edge's faces: (a, v, c) = h n1 hp, (v, b, c) = h1 hn n1t, (v, a, d) = t tn n2,
    // (b, v, d) = t1 n2t tp, with h1 = 2 e0, n1 = 2 (e0 + 1), n2 = 2 (e0 + 2) + 0 (d -> v).
    const Point pa = corner[h], pb = corner[hn], pc = corner[hp], pd = corner[tp];
    const Point pv = (1 - s) * pa + s * pb;
    corner.resize(r.mesh.halfedge_count());
    const Index h1 = 2 * e0, t1 = h1 + 1, n1 = 2 * (e0 + 1), n1t = n1 + 1, n2 = 2 * (e0 + 2), n2t = n2 + 1;
    corner[h] = pa, corner[n1] = pv, corner[hp] = pc;
    corner[h1] = pv, corner[hn] = pb, corner[n1t] = pc;
    corner[t] = pv, corner[tn] = pa, corner[n2] = pd;
    corner[t1] = pb, corner[n2t] = pv, corner[tp] = pd;
  }

  SurfacePoint p;
  p.face = f1;
  int zero = -1, zeros = 0;
  for (int k = 0; k < 3; ++k) {
    p.bary[k] = (1 - s) * ba[k] + s * bb[k];
    if (p.bary[k] == 0.0) zero = k, ++zeros;
  }
  if (zeros == 1) {  // on the input edge opposite corner `zero`
    const int k1 = (zero + 1) % 3, k2 = (zero + 2) % 3;
    const Index h0 = input_.face_halfedge(f1);
    p.input_halfedge = k1 == 0 ? h0 : k1 == 1 ? input_.next(h0) : input_.prev(h0);
    p.t = p.bary[k2];
  }
  r.input_point.push_back(p);
  return v;
}

void Refiner::embed_corners() {
  const CutMesh cm = cut_along_edges(r.mesh, EdgeData<char>(wall));
  const detail::DiskEmbedding embedding = detail::tutte_embedding(
      cm.mesh, 0, [&](Index k) { return r.lengths[HalfedgeMesh::edge(cm.original_halfedge[k])]; });
  if (!embedding.failure.empty()) throw Failure("embedding the cut disk: " + embedding.failure);
  corner.assign(r.mesh.halfedge_count(), Point::Zero());
  for (Index k = 0; k < cm.mesh.halfedge_count(); ++k)
    if (!cm.mesh.is_boundary_halfedge(k)) corner[cm.original_halfedge[k]] = embedding.position[cm.mesh.tail(k)];
}

std::vector<Index> Refiner::straight_ray(Index from, Index to_corner) {
  const HalfedgeMesh& m = r.mesh;
  const Index to = m.tail(to_corner);
  const Point target = corner[to_corner];
  const Point p0 = corner[outgoing_of(from).front()], dir = target - p0;
  auto side = [&](Index h) { return cross2(dir, corner[h] - p0); };
  // The face around vertex v (on the line) the segment enters: its halfedge leaving v.
  auto fan_face = [&](Index v) {
    Index first = kInvalidIndex;
    double best = -1e300;
    for (Index h : outgoing_of(v)) {
      if (m.is_boundary_halfedge(h)) continue;
      const Point pf = corner[h], d = dir.normalized();
      const double score =
          std::min(cross2((corner[m.next(h)] - pf).normalized(), d), cross2(d, (corner[m.prev(h)] - pf).normalized()));
      if (score > best) best = score, first = h;
    }
    return first;
  };
  // Snapping onto a vertex near the segment instead of crossing an edge right beside it avoids
  // slivers. The vertex moves onto the segment (so later rays still cannot cross this one),
  // which is allowed when it is free and its triangles stay positively oriented.
  constexpr double kSnap = 0.2;
  auto try_snap = [&](Index v) {
    if (blocked[v]) return false;
    const Point d = dir.normalized();
    const Point moved = p0 + (corner[outgoing_of(v).front()] - p0).dot(d) * d;
    for (Index h : outgoing_of(v)) {
      const Point b = corner[m.next(h)], c = corner[m.prev(h)];
      const double before = cross2(b - corner[h], c - corner[h]), after = cross2(b - moved, c - moved);
      if (!(after > 0.25 * before)) return false;
    }
    for (Index h : outgoing_of(v)) corner[h] = moved;
    return true;
  };
  // Events: a crossing (halfedge on the side the segment comes from, parameter from its tail)
  // or a vertex the segment passes (with the halfedge of the face it leaves the vertex into).
  struct Event {
    Index halfedge;
    double s;  // < 0: a vertex event, halfedge = its fan halfedge
  };
  std::vector<Event> events;
  Index fan = fan_face(from);
  Index g = m.next(fan);
  for (Index guard = 0;; ++guard) {
    if (guard > m.face_count()) throw Failure("a ray did not reach its end");
    // In the face of g: does it hold the end? (Only right after leaving a vertex.)
    if (fan != kInvalidIndex) {
      if (m.head(fan) == to && corner[m.next(fan)] == target) break;
      if (m.tail(m.prev(fan)) == to && corner[m.prev(fan)] == target) break;
    }
    if (wall[HalfedgeMesh::edge(g)]) throw Failure("a ray met a wall before its end");
    const double da = side(g), db = side(m.next(g));
    if (da * db > 0 || da == db) throw Failure("a ray lost its way (degenerate embedding)");
    const double t = da / (da - db);
    const Index near = t < kSnap ? m.tail(g) : t > 1 - kSnap ? m.head(g) : kInvalidIndex;
    const Index previous_edge =
        events.empty() || events.back().s < 0 ? kInvalidIndex : HalfedgeMesh::edge(events.back().halfedge);
    const bool near_previous =
        previous_edge != kInvalidIndex && (m.tail(2 * previous_edge) == near || m.head(2 * previous_edge) == near);
    if (near != kInvalidIndex && near != to && !near_previous && try_snap(near)) {
      fan = fan_face(near);
      events.push_back({fan, -1});
      g = m.next(fan);
      continue;
    }
    events.push_back({g, t});
    fan = kInvalidIndex;
    // gt runs head(g) -> tail(g) in the next face, n1 from tail(g) to its third vertex, n2 back.
    const Index gt = HalfedgeMesh::twin(g), n1 = m.next(gt), n2 = m.next(n1);
    if (m.tail(n2) == to && corner[n2] == target) break;
    // The line separates tail(g) from head(g); it leaves between the third vertex and the one
    // of those two on the other side of it.
    g = (side(n2) > 0) == (side(gt) > 0) ? n1 : n2;
  }
  // Realize: split at the crossings in order; each new point is joined to the previous one
  // (the vertex opposite the crossed halfedge in its face at that time).
  std::vector<Index> path;
  Index previous = from, far_edge = kInvalidIndex, last_fan = fan_face(from);
  auto halfedge_between = [&](Index u, Index w) {
    Index found = kInvalidIndex;
    for (Index h : outgoing_of(u))
      if (m.head(h) == w) {
        if (found != kInvalidIndex) throw Failure("a ray passes two vertices joined twice");
        found = h;
      }
    if (found == kInvalidIndex) throw Failure("a ray's consecutive points are not joined");
    return found;
  };
  for (const Event& event : events) {
    if (event.s < 0) {
      const Index w = m.tail(event.halfedge);
      path.push_back(far_edge != kInvalidIndex ? (m.tail(2 * far_edge) == previous ? 2 * far_edge : 2 * far_edge + 1)
                                               : halfedge_between(previous, w));
      previous = w, far_edge = kInvalidIndex, last_fan = event.halfedge;
      continue;
    }
    const Index h = event.halfedge, e = HalfedgeMesh::edge(h);
    const bool even = h == 2 * e;
    const Index e0 = m.edge_count();
    const Index v = split(e, even ? event.s : 1 - event.s);
    const Index back = even ? e0 + 1 : e0 + 2;  // split's new edge to the vertex opposite h
    path.push_back(m.tail(2 * back) == previous ? 2 * back : 2 * back + 1);
    if (m.head(path.back()) != v) throw Failure("a ray's crossing is not joined to its previous point");
    previous = v, far_edge = even ? e0 + 2 : e0 + 1, last_fan = kInvalidIndex;
  }
  (void)last_fan;
  path.push_back(far_edge != kInvalidIndex ? (m.tail(2 * far_edge) == previous ? 2 * far_edge : 2 * far_edge + 1)
                                           : halfedge_between(previous, to));
  if (m.head(path.back()) != to) throw Failure("a ray's last edge is missing");
  return path;
}

void Refiner::split_chords(const std::vector<Index>& vertices) {
  std::vector<Index> edges;
  for (Index v : vertices) {
    if (!blocked[v]) continue;
    const Index start = r.mesh.vertex_halfedge(v);
    Index h = start;
    do {
      if (!wall[HalfedgeMesh::edge(h)] && blocked[r.mesh.head(h)]) edges.push_back(HalfedgeMesh::edge(h));
      h = r.mesh.next_outgoing(h);
    } while (h != start);
  }
  for (Index e : edges) {
    const Index h = 2 * e;
    if (!wall[e] && blocked[r.mesh.tail(h)] && blocked[r.mesh.head(h)]) split(e);
  }
}

std::vector<Index> Refiner::chord(const std::vector<Index>& from_corners, Index to_corner) const {
  const CutMesh cm = cut_along_edges(r.mesh, EdgeData<char>(wall));
  std::vector<Index> cut_of(r.mesh.halfedge_count(), kInvalidIndex);
  for (Index k = 0; k < cm.mesh.halfedge_count(); ++k)
    if (!cm.mesh.is_boundary_halfedge(k)) cut_of[cm.original_halfedge[k]] = k;
  std::vector<Index> from;
  for (Index h : from_corners) from.push_back(cm.mesh.tail(cut_of[h]));
  const detail::ChordPath path = detail::tutte_chord_path(cm.mesh, from, cm.mesh.tail(cut_of[to_corner]), [&](Index k) {
    return r.lengths[HalfedgeMesh::edge(cm.original_halfedge[k])];
  });
  if (path.halfedges.empty()) throw Failure("routing a loop: " + path.failure);
  std::vector<Index> out;
  for (Index k : path.halfedges) out.push_back(cm.original_halfedge[k]);
  return out;
}

std::vector<Index> Refiner::route(const std::vector<Index>& sources, const std::vector<Index>& targets,
                                  const std::vector<Index>& band_around, int band_width) {
  const HalfedgeMesh& m = r.mesh;
  constexpr double kRepulsion = 8.0;
  if (hops_.empty()) {
    hops_.assign(m.vertex_count(), kHopCap);
    std::vector<Index> all;
    for (Index v = 0; v < m.vertex_count(); ++v) all.push_back(v);
    settle_hops(all, true);
  }
  const std::vector<Index> band = band_width > 0 ? mark_band(band_around, band_width) : std::vector<Index>{};
  auto cost = [&](Index h) -> double {
    const Index w = m.head(h);
    if (band_width > 0 && !blocked[w] && !band_[w]) return std::numeric_limits<double>::infinity();
    const double k = hops_[w] == 0 ? hops_[m.tail(h)] : hops_[w];
    return r.lengths[HalfedgeMesh::edge(h)] * (1.0 + kRepulsion / (k * k));
  };
  std::vector<Index> path = cheapest_path(cost, sources, targets);
  for (Index v : band) band_[v] = 0;
  return path;
}

std::vector<Index> Refiner::mark_band(const std::vector<Index>& from, int width) {
  const HalfedgeMesh& m = r.mesh;
  band_.resize(m.vertex_count(), 0);
  std::vector<Index> band, ring, next;
  for (Index w : from)
    if (!blocked[w] && !band_[w]) band_[w] = 1, band.push_back(w), ring.push_back(w);
  for (int level = 1; level < width && !ring.empty(); ++level) {
    next.clear();
    for (Index v : ring)
      for_each_outgoing(v, [&](Index h) {
        const Index w = m.head(h);
        if (!blocked[w] && !band_[w]) band_[w] = 1, band.push_back(w), next.push_back(w);
      });
    std::swap(ring, next);
  }
  return band;
}

void Refiner::raise(const std::vector<Index>& path) {
  std::vector<Index> vertices, changed;
  for (Index h : path) {
    wall[HalfedgeMesh::edge(h)] = 1;
    vertices.push_back(r.mesh.head(h));
    if (!blocked[r.mesh.head(h)]) changed.push_back(r.mesh.head(h));
    blocked[r.mesh.head(h)] = 1;
  }
  vertices.push_back(r.mesh.tail(path.front()));
  const Index before = r.mesh.vertex_count();
  split_chords(vertices);
  if (!hops_.empty()) {  // the newly blocked vertices and the chords' midpoints
    for (Index v = before; v < r.mesh.vertex_count(); ++v) changed.push_back(v);
    update_hops(changed);
  }
}

void Refiner::lower(const std::vector<Index>& path) {
  for (Index h : path) wall[HalfedgeMesh::edge(h)] = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) blocked[r.mesh.head(path[k])] = 0;
  if (!hops_.empty()) {
    std::vector<Index> vertices;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) vertices.push_back(r.mesh.head(path[k]));
    update_hops(vertices);
  }
}

std::vector<Index> Refiner::outgoing_of(Index v) const {
  std::vector<Index> out;
  const Index start = r.mesh.vertex_halfedge(v);
  Index h = start;
  do out.push_back(h), h = r.mesh.next_outgoing(h);
  while (h != start);
  return out;
}

void Refiner::update_hops(const std::vector<Index>& changed) {
  const HalfedgeMesh& m = r.mesh;
  hops_.resize(m.vertex_count(), kHopCap);
  in_region_.resize(m.vertex_count(), 0);
  std::vector<Index> region, ring, next;
  for (Index v : changed)
    if (!in_region_[v]) in_region_[v] = 1, region.push_back(v), ring.push_back(v);
  for (int level = 1; level < kHopCap && !ring.empty(); ++level) {
    next.clear();
    for (Index v : ring) {
      if (level > 1 && blocked[v]) continue;
      for_each_outgoing(v, [&](Index h) {
        const Index w = m.head(h);
        if (!in_region_[w] && !blocked[w]) in_region_[w] = 1, region.push_back(w), next.push_back(w);
      });
    }
    std::swap(ring, next);
  }
  settle_hops(region, false);
  for (Index v : region) in_region_[v] = 0;
}

void Refiner::settle_hops(const std::vector<Index>& region, bool whole) {
  const HalfedgeMesh& m = r.mesh;
  std::array<std::vector<Index>, kHopCap> bucket;
  for (Index v : region) hops_[v] = blocked[v] ? 0 : kHopCap;
  for (Index v : region) {
    if (!whole && !blocked[v])
      for_each_outgoing(v, [&](Index h) {
        const Index w = m.head(h);
        if (!in_region_[w])
          hops_[v] = std::min<std::uint8_t>(hops_[v], std::uint8_t(std::min<int>(kHopCap, hops_[w] + 1)));
      });
    if (hops_[v] < kHopCap) bucket[hops_[v]].push_back(v);
  }
  for (int level = 0; level + 1 < kHopCap; ++level)
    for (std::size_t k = 0; k < bucket[level].size(); ++k) {
      const Index v = bucket[level][k];
      if (hops_[v] != level) continue;
      for_each_outgoing(v, [&](Index h) {
        const Index w = m.head(h);
        if ((whole || in_region_[w]) && hops_[w] > level + 1) {
          hops_[w] = std::uint8_t(level + 1);
          bucket[level + 1].push_back(w);
        }
      });
    }
}

std::array<double, 3> Refiner::bary_in(const SurfacePoint& p, Index f) const {
  if (p.face == f) return p.bary;
  const Triangle t = input_.face_vertices(f);
  std::array<double, 3> out{0, 0, 0};
  auto corner = [&](Index v) {
    for (int k = 0; k < 3; ++k)
      if (t[k] == v) return k;
    throw Failure("refinement: vertex " + std::to_string(v) + " is not a corner of input face " + std::to_string(f));
  };
  if (p.input_vertex != kInvalidIndex) {
    out[corner(p.input_vertex)] = 1;
    return out;
  }
  if (p.input_halfedge != kInvalidIndex) {
    const Index h = p.input_halfedge;
    if (input_.face(h) != f && input_.face(HalfedgeMesh::twin(h)) != f)
      throw Failure("refinement: a split point is not on input face " + std::to_string(f));
    out[corner(input_.tail(h))] = 1 - p.t;
    out[corner(input_.head(h))] = p.t;
    return out;
  }
  throw Failure("refinement: a split point inside one input face is used from another");
}

}  // namespace erlangen::basis_detail
