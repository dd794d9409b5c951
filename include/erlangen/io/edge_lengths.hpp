// Intrinsic input and output: one line "i j length" per edge, with the 0-based vertex indices of
// the mesh file. `--lengths FILE` gives the metric instead of the vertex positions; lengths.txt
// written by `erlangen flow` has the same format.
#pragma once

#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <span>
#include <string>
#include <string_view>

namespace erlangen {

// Lengths for every edge of `surface.mesh`. '#' starts a comment; blank lines are ignored.
// \throw InputError naming the line for a bad token, an index pair that is not an edge, an edge
//        given twice, a length that is not positive and finite; for edges with no length; and
//        GeometryError naming the face whose lengths violate the triangle inequality.
EdgeData<double> read_edge_lengths(const std::string& path, const Surface& surface);
// The same on a lengths file's text already in memory; `source` names it in messages.
EdgeData<double> edge_lengths_from_text(std::string_view text, const std::string& source, const Surface& surface);

// One "i j length" entry: file vertex indices (0-based, either order) and the edge's length.
struct EdgeLengthRow {
  long long i = 0, j = 0;
  double length = 0;
};

// The same from rows already in memory (an E x 3 array, as the Python module takes them), with
// the same checks and messages, each naming its row from 0 ("lengths row 4: edge (0, 1) is given
// twice (first at row 1)") or, for the missing edges and the triangle inequality, "lengths: ...".
EdgeData<double> edge_lengths_from_rows(const Surface& surface, std::span<const EdgeLengthRow> rows);

// Writes every edge as "i j length" (file vertex indices, i < j) with round-trip precision.
void write_edge_lengths(const std::string& path, const Surface& surface, const EdgeData<double>& lengths);

}  // namespace erlangen
