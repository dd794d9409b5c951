// Intrinsic input and output: one line "i j length" per edge, with the 0-based vertex indices of
// the mesh file. `--lengths FILE` gives the metric instead of the vertex positions; lengths.txt
// written by `erlangen flow` has the same format.
#pragma once

#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <string>

namespace erlangen {

// Lengths for every edge of `surface.mesh`. '#' starts a comment; blank lines are ignored.
// \throw InputError naming the line for a bad token, an index pair that is not an edge, an edge
//        given twice, a length that is not positive and finite; for edges with no length; and
//        GeometryError naming the face whose lengths violate the triangle inequality.
EdgeData<double> read_edge_lengths(const std::string& path, const Surface& surface);

// Writes every edge as "i j length" (file vertex indices, i < j) with round-trip precision.
void write_edge_lengths(const std::string& path, const Surface& surface, const EdgeData<double>& lengths);

}  // namespace erlangen
