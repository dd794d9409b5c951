// Combinatorics of a raw triangle list, before it is known to be a surface: the undirected edges
// and which corners use them, connected components, orientability, vertex fans, boundary loops
// and duplicate faces. `info` reports these for any file, however broken; `build_surface` uses
// them to refuse bad input with a precise message. Everything here is linear or n log n.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <array>
#include <vector>

namespace erlangen {

// Corner c = 3 t + k of triangle t stands for the directed edge tri[k] -> tri[(k + 1) % 3] and
// for the vertex tri[k].
struct SoupEdges {
  std::vector<std::array<Index, 2>> vertices;  // per edge, (smaller, larger) vertex index
  std::vector<Index> corner_offsets;           // edge e's corners: corners[offsets[e] .. offsets[e+1])
  std::vector<Index> corners;
  std::vector<Index> corner_edge;  // per corner; kInvalidIndex when tail == head

  Index edge_count() const { return Index(vertices.size()); }
  Index face_count(Index e) const { return corner_offsets[e + 1] - corner_offsets[e]; }
};

SoupEdges build_soup_edges(const std::vector<Triangle>& triangles, Index vertex_count);

// Labels faces by connected component; faces are connected when they share an edge, so two
// pieces touching at a single vertex are two components (with a non-manifold vertex between
// them). Components are numbered by decreasing size (0 is the largest).
struct Components {
  std::vector<Index> face_component;
  std::vector<Index> face_counts;  // per component
};
Components face_components(const std::vector<Triangle>& triangles, const SoupEdges& edges);

// True when some directed edge is used by two faces: then the faces are not consistently
// oriented whatever the rest of the mesh looks like (a duplicated face, or a non-manifold edge
// with two faces on the same side).
bool has_repeated_directed_edge(const std::vector<Triangle>& triangles, const SoupEdges& edges);

// Tries to orient every face consistently with its neighbours across manifold edges (edges with
// exactly two faces). `flip[t]` says which faces must be reversed; within each component the
// smaller set is flipped so the majority orientation is kept.
struct Orientation {
  bool orientable = true;             // no orientation conflict exists
  bool consistently_oriented = true;  // no face needs flipping
  std::vector<char> flip;             // per triangle
  Index flip_count = 0;
  // When not orientable: an edge whose two faces cannot be made consistent.
  Index conflict_edge = kInvalidIndex;
};
Orientation orient_faces(const std::vector<Triangle>& triangles, const SoupEdges& edges);

// Number of fans (edge-connected groups of triangles) around each vertex; 0 for an unused
// vertex. A manifold vertex has exactly one.
std::vector<Index> vertex_fan_counts(const std::vector<Triangle>& triangles, const SoupEdges& edges,
                                     Index vertex_count);

// Boundary edges are edges of exactly one face. A boundary loop is a connected set of boundary
// edges (on a manifold these are disjoint circles).
struct BoundaryLoop {
  std::vector<Index> edges;
};
std::vector<BoundaryLoop> boundary_loops(const SoupEdges& edges, Index vertex_count);

// Pairs (first, duplicate) of triangles with the same vertex set, in any order or orientation,
// ordered by the duplicate. Duplicates share every edge, so only faces meeting at an edge are
// compared: linear time.
std::vector<std::array<Index, 2>> duplicate_faces(const std::vector<Triangle>& triangles, const SoupEdges& edges);

// The gluing of an oriented manifold: corner_twin[c] is the other corner on c's edge, or
// kInvalidIndex on the boundary (input for HalfedgeMesh::from_glued_corners). Requires every
// edge to have at most two faces.
std::vector<Index> manifold_corner_twins(const SoupEdges& edges, Index corner_count);

}  // namespace erlangen
