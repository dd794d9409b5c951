// A shortest system of loops through one base vertex of a closed orientable surface: the greedy
// tree-cotree construction with a shortest-path tree.
//
// J. Erickson, K. Whittlesey, "Greedy optimal homotopy and homology generators", SODA 2005.
// D. Eppstein, "Dynamic generators of topologically embedded graphs", SODA 2003 (tree-cotree).
// Paper: Jin, Luo, Yau, Gu, "Computing surface hyperbolic structure and real projective
// structure", §2.4 and §4.1 step 1.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <optional>
#include <string>
#include <vector>

namespace erlangen {

// A closed edge path through a base vertex: vertices.front() == vertices.back() is the base, and
// halfedges[k] runs from vertices[k] to vertices[k + 1].
struct SurfaceLoop {
  std::vector<Index> vertices;
  std::vector<Index> halfedges;
  double length = 0;
};

// The same loop traversed backwards.
SurfaceLoop reversed(const SurfaceLoop& loop);

// A vertex near the middle of the surface: the minimizer of max(d(p, .), d(q, .)) where p, q are
// the ends of a double-sweep approximate diameter (two Dijkstra runs and one scan). Loops
// through it are short in every direction and their corners sit far from the extremities, which
// is what the hyperbolic layout later wants of the fundamental domain's base point.
Index default_base_vertex(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

// Up to `count` base points to try in turn, default_base_vertex() first: then, among the central
// vertices (max(d(p, .), d(q, .)) within 25% of its minimum), each one farthest from those
// already chosen. The fundamental domain's reach, and so the layout's precision, swings with the
// base point at high genus (reach 11-44 over the vertices of one genus-6 mesh); spread-out
// central candidates are what a retry wants. Like default_base_vertex() (whose sweep starts at
// vertex 0) the set can depend on the numbering; the sampling itself uses distances only.
std::vector<Index> base_vertex_candidates(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, int count);

struct HomotopyBasisOptions {
  std::optional<Index> base_vertex;  // none: default_base_vertex()
};

enum class HomotopyBasisStatus { Ok, NotClosed, InvalidBaseVertex, NotConnected };
std::string homotopy_basis_status_message(HomotopyBasisStatus status);

struct HomotopyBasis {
  HomotopyBasisStatus status = HomotopyBasisStatus::Ok;
  std::string reason;  // empty when Ok
  Index base_vertex = kInvalidIndex;
  int genus = 0;
  // One loop per edge in neither the tree nor the cotree: tree path base -> u, the edge u -> v,
  // tree path v -> base. Two loops share the tree path from the base to where they part, and a
  // loop revisits its own tree path when that path is shared by both of its ends (a spur).
  std::vector<SurfaceLoop> loops;
  std::vector<Index> generator_edges;  // the edge closing each loop, in loop order
  EdgeData<char> tree_edge;            // the shortest-path tree from the base vertex
  EdgeData<char> cotree_edge;          // the dual maximum spanning tree
  VertexData<double> distance;         // from the base vertex
};

// Shortest-path tree T from the base, then a maximum spanning tree of the dual graph of the
// edges not in T under weight d(u) + l(uv) + d(v); each of the 2g remaining edges closes a loop.
// Cost: O(n log n). Precondition: a connected mesh (checked; NotConnected otherwise).
HomotopyBasis homotopy_basis(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                             const HomotopyBasisOptions& options = {});

}  // namespace erlangen
