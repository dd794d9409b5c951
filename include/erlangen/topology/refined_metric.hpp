// A flat metric of the input mesh carried over to the mesh refined by canonical_basis(): every
// refined vertex lies at a known point of an input face (RefinedMesh::input_point), so each
// refined edge is a segment inside one flat input triangle and its length is measured there.
// The refined metric is then flat wherever the input's is, and isometric to it; in particular a
// mirror-symmetric metric on a double stays symmetric, which the flow on an (asymmetrically)
// refined double would not be.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/topology/canonical_basis.hpp"

namespace erlangen {

// Euclidean lengths of refined.mesh's edges from Euclidean `lengths` on `input` (the mesh the
// basis was computed on). \throw std::logic_error when a refined face's vertex does not lie on its
// input face (which a valid refinement rules out).
EdgeData<double> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input, const EdgeData<double>& lengths);

}  // namespace erlangen
