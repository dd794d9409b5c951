// The polygonal schema of a one-vertex loop system and the word bookkeeping of cut and paste
// (canonical_basis.cpp): a schema is the cyclic word of signed loop letters read round the disk
// the loops cut, and each cut-and-paste step predicts the word it must produce. Internal to
// src/topology.
#pragma once

#include "canonical_basis_refiner.hpp"  // Failure

#include "erlangen/mesh/halfedge_mesh.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace erlangen::basis_detail {

// The polygonal schema of a one-vertex system of loops, read from the cyclic order of the loop
// ends around the base. Letter +(i+1) is loop i forwards, -(i+1) backwards.
struct Schema {
  std::vector<int> word;
  std::vector<Index> out_dart;  // per side: the halfedge it leaves the base by
  std::unordered_map<Index, int> dart;
};

// The schema of `loops` (halfedge paths on m from the base back to it), walking the boundary of
// the disk they cut with the disk on the left. Stops after 4 * loops.size() + 1 sides, so a
// system that does not cut one disk shows as a word of the wrong length.
Schema trace_schema(const HalfedgeMesh& m, const std::vector<std::vector<Index>>& loops);

// Where `letter` stands in `word`. \throw Failure when it is missing.
int position(const std::vector<int>& word, int letter);

// `word` rotated to start at index r.
std::vector<int> rotated(const std::vector<int>& word, int r);

// Whether b is a rotation of a.
bool cyclically_equal(const std::vector<int>& a, const std::vector<int>& b);

// The letters as signed numbers joined by spaces, for messages.
std::string word_text(const std::vector<int>& w);

// Appends word[from, to) to w.
void append(std::vector<int>& w, const std::vector<int>& word, int from, int to);

}  // namespace erlangen::basis_detail
