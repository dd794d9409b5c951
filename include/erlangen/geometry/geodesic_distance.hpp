// Geodesic distance from a vertex on the intrinsic (edge-length) metric by fast marching
// (Kimmel and Sethian, "Computing geodesic paths on manifolds", PNAS 1998), with the update of
// each triangle done by unfolding: the two known vertices and the point source they imply are
// laid out in the plane beside the triangle, and the third vertex gets its straight-line distance
// when that line enters through the known edge, else the shorter way along the two edges.
//
// Unlike Dijkstra on the edge graph, which overestimates and jitters by up to an edge length
// between neighbours, the result is exact wherever the surface is flat and the source visible
// (in particular within the star of the source and across its link), and smooth elsewhere: what
// a start for a conformal factor needs (spherical_uniformization.hpp). Only edge lengths are read.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

// Per vertex, the approximate geodesic distance from `source` (infinity when unreachable).
// \throw std::invalid_argument for a source out of range.
std::vector<double> fast_marching_distance(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, Index source);

}  // namespace erlangen
