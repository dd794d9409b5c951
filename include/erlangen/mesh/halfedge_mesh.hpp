// An index-based halfedge mesh of an oriented triangulated surface, closed or with boundary,
// after geometry-central's SurfaceMesh: elements are plain indices into flat arrays and the twin of
// halfedge h is h ^ 1, so edge e owns halfedges 2e and 2e + 1. Boundary halfedges carry
// face == kInvalidIndex and are linked by next/prev around their boundary loop. The connectivity
// may become a Delta-complex under flips (two faces sharing two edges, self-loops), which intrinsic
// triangulations need; nothing here assumes a simplicial complex.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <vector>

namespace erlangen {

class HalfedgeMesh {
 public:
  HalfedgeMesh() = default;

  // Builds the mesh from consistently oriented triangles over vertices 0..vertex_count-1.
  // Preconditions (checked; see build_surface for friendly, located messages on raw input): every
  // vertex is used, no triangle repeats a vertex, each directed edge appears at most once, each
  // undirected edge has at most two triangles, and every vertex has a single fan of triangles.
  // \throw TopologyError when a precondition fails.
  static HalfedgeMesh from_triangles(const std::vector<Triangle>& triangles, Index vertex_count);

  // Builds the mesh with the gluing given explicitly: corner c = 3 f + k (the directed edge
  // triangles[f][k] -> triangles[f][k+1]) is glued to corner_twin[c], or is a boundary edge when
  // that is kInvalidIndex. This expresses Delta-complexes (two edges between the same vertices),
  // as in the double cover of a disk with an edge joining two boundary vertices.
  // \throw TopologyError when the gluing is not symmetric and orientation-reversing, or when a
  //        vertex does not have a single fan.
  static HalfedgeMesh from_glued_corners(const std::vector<Triangle>& triangles, Index vertex_count,
                                         const std::vector<Index>& corner_twin);

  Index vertex_count() const { return Index(vertex_halfedge_.size()); }
  Index face_count() const { return Index(face_halfedge_.size()); }
  Index edge_count() const { return Index(halfedge_vertex_.size() / 2); }
  Index halfedge_count() const { return Index(halfedge_vertex_.size()); }
  Index boundary_loop_count() const { return Index(boundary_loop_halfedge_.size()); }
  int euler_characteristic() const { return vertex_count() - edge_count() + face_count(); }

  // Halfedge navigation. tail(h) -> head(h); face(h) lies to the left of h.
  static Index twin(Index h) { return h ^ 1; }
  static Index edge(Index h) { return h >> 1; }
  static Index edge_halfedge(Index e) { return 2 * e; }
  Index next(Index h) const { return halfedge_next_[h]; }
  Index prev(Index h) const { return halfedge_prev_[h]; }
  Index tail(Index h) const { return halfedge_vertex_[h]; }
  Index head(Index h) const { return halfedge_vertex_[twin(h)]; }
  Index face(Index h) const { return halfedge_face_[h]; }
  bool is_boundary_halfedge(Index h) const { return halfedge_face_[h] == kInvalidIndex; }
  bool is_boundary_edge(Index e) const { return is_boundary_halfedge(2 * e) || is_boundary_halfedge(2 * e + 1); }

  // An outgoing halfedge of v. For a boundary vertex it is the interior halfedge that follows
  // the boundary in counter-clockwise order, so rotating with next_outgoing() visits every corner
  // of v from one boundary edge to the other.
  Index vertex_halfedge(Index v) const { return vertex_halfedge_[v]; }
  // The next outgoing halfedge of tail(h) counter-clockwise (through the face of h), and its
  // inverse. Around a boundary vertex the cycle also visits its outgoing boundary halfedge.
  Index next_outgoing(Index h) const { return twin(prev(h)); }
  Index prev_outgoing(Index h) const { return next(twin(h)); }
  bool is_boundary_vertex(Index v) const { return is_boundary_halfedge(prev_outgoing(vertex_halfedge_[v])); }
  Index degree(Index v) const;

  Index face_halfedge(Index f) const { return face_halfedge_[f]; }
  Triangle face_vertices(Index f) const {
    const Index h = face_halfedge_[f];
    return {tail(h), tail(next(h)), tail(prev(h))};
  }
  // One boundary halfedge of boundary loop b; its loop follows next().
  Index boundary_loop_halfedge(Index b) const { return boundary_loop_halfedge_[b]; }

  // Faces as vertex triples, in face order (for writers).
  std::vector<Triangle> triangles() const;

  // Replaces interior edge e, diagonal of the quadrilateral formed by its two faces, with the
  // other diagonal. Returns false (and changes nothing) for a boundary edge, when both sides of
  // e are the same face, or when an endpoint has degree 2 unless `allow_self_folded`: the flip
  // then leaves that endpoint with degree 1 inside a self-folded triangle, which intrinsic
  // (Delta-complex) triangulations need. Face and edge indices are kept; only connectivity changes.
  bool flip_edge(Index e, bool allow_self_folded = false);

  // Inserts a new vertex on edge e, splitting each adjacent face in two. Returns the new vertex.
  // The halfedge 2e keeps its tail and now ends at the new vertex.
  Index split_edge(Index e);

  // Checks every invariant (twin/next/prev consistency, faces are triangles, vertex halfedges
  // valid). \throw std::logic_error describing the first violation; for tests.
  void check_invariants() const;

 private:
  void rebuild_boundary_loops();
  // Links h0 -> h1 -> h2 as the triangle f.
  void set_face(Index f, Index h0, Index h1, Index h2);
  // Re-establishes the vertex_halfedge convention for v after local surgery.
  void reset_vertex_halfedge(Index v, Index any_outgoing);
  Index new_edge();

  std::vector<Index> halfedge_next_, halfedge_prev_, halfedge_vertex_, halfedge_face_;
  std::vector<Index> vertex_halfedge_, face_halfedge_, boundary_loop_halfedge_;
};

}  // namespace erlangen
