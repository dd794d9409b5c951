// A flat or hyperbolic metric of the input mesh carried over to the mesh refined by
// canonical_basis(): every refined vertex lies at a known point of an input face
// (RefinedMesh::input_point), so each refined edge is a segment inside one input triangle and its
// length is measured there. The refined metric is then flat (hyperbolic) wherever the input's is,
// and isometric to it; the flow runs on the input, without the refinement's slivers; and a
// mirror-symmetric metric on a double stays symmetric, which the flow on an (asymmetrically)
// refined double would not be.
#pragma once

#include "erlangen/core/quad.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/topology/canonical_basis.hpp"

namespace erlangen {

// Euclidean lengths of refined.mesh's edges from Euclidean `lengths` on `input` (the mesh the
// basis was computed on). \throw std::logic_error when a refined face's vertex does not lie on its
// input face (which a valid refinement rules out).
EdgeData<double> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                      const EdgeData<double>& lengths);
// The same in quadruple precision, for a flat metric polished in it (quad_flat_metric.hpp): a
// refined edge inside a face of size e^-38 (the flat metric of a torus with thin parts) keeps its
// digits.
EdgeData<Quad> refined_flat_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                    const EdgeData<Quad>& lengths);

// Hyperbolic lengths of refined.mesh's edges from hyperbolic `lengths` on `input`: each input
// face is the hyperbolic triangle of its lengths, a refined vertex the point of it with the same
// barycentric coordinates in the Klein model (the projective map from the input's Euclidean
// triangle, which keeps straight segments straight), each refined edge the geodesic between two
// such points. The refined metric is then hyperbolic (zero curvature at every new vertex) and
// isometric to the input's. \throw std::logic_error as refined_flat_lengths.
EdgeData<double> refined_hyperbolic_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                            const EdgeData<double>& lengths);
// The same in quadruple precision, for a metric polished in it (quad_polish.hpp): the double
// version rounds a refined edge of length l to ~1e-16 / l relative (a chord of two points of
// norm ~1), which leaves the refined vertices a curvature far above the polished metric's.
EdgeData<Quad> refined_hyperbolic_lengths(const RefinedMesh& refined, const HalfedgeMesh& input,
                                          const EdgeData<Quad>& lengths);

}  // namespace erlangen
