// Independent checks of a system of loops on a closed surface, written apart from the
// construction in canonical_basis.cpp so a test does not trust the builder's own bookkeeping:
// algebraic intersection numbers from the cyclic order of edges at shared vertices, and the
// Euler characteristic, boundary and word of the surface cut along the loops.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/topology/homotopy_basis.hpp"

#include <string>
#include <vector>

namespace erlangen {

// Signed count of the crossings of b over a: +1 for each crossing where b passes from the right
// of a to its left (so a standard basis a, b of the torus with the word a b a^-1 b^-1 read
// counter-clockwise around its square has <a, b> = +1). Crossings are read at every vertex the
// loops share, including the base vertex, from how the four half-paths interleave in the cyclic
// order of edges there; touching without crossing counts 0.
// \throw std::invalid_argument when the loops share an edge (the count is then not local).
int algebraic_intersection(const HalfedgeMesh& mesh, const SurfaceLoop& a, const SurfaceLoop& b);
// All of them at once: entry (i, j) is <loops[i], loops[j]>, the diagonal 0. One pass over the
// loops' vertices and, at each vertex several loops share, over its edges and pairs of passes,
// where 2g separate calls per loop would walk the base's whole ring for each of g(2g - 1) pairs
// (at high genus the base has thousands of edges).
std::vector<std::vector<int>> algebraic_intersection_matrix(const HalfedgeMesh& mesh,
                                                            const std::vector<SurfaceLoop>& loops);

// Empty when every loop is a closed edge path starting and ending at `base`, simple (no vertex
// twice apart from the base at both ends) and any two loops meet only at the base and share no
// edge; otherwise a description of the first defect.
std::string loop_system_defect(const HalfedgeMesh& mesh, const std::vector<SurfaceLoop>& loops, Index base);

struct CutReading {
  int euler_characteristic = 0;
  Index component_count = 0;
  Index boundary_loop_count = 0;
  // The sides of the boundary read counter-clockwise (surface on the left), split at the copies
  // of the base vertex: "name" when a side follows its loop forwards, "name^-1" backwards; the
  // cyclic word is rotated to start at names[0] when that occurs. Empty unless there is exactly
  // one boundary loop.
  std::vector<std::string> word;
  std::string word_string;  // the tokens joined by single spaces
};

// Cuts the mesh along the loops' edges and reads the result. names[i] labels loops[i].
CutReading read_cut_along_loops(const HalfedgeMesh& mesh, const std::vector<SurfaceLoop>& loops,
                                const std::vector<std::string>& names, Index base);

}  // namespace erlangen
