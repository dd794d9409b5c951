// The input's edges followed through the intrinsic Delaunay flips of the vertex-scaling flow:
// flips never move vertices, so what an input edge becomes in the final triangulation
// T' is a homotopy class of paths rel its endpoints, represented by an edge path of T'.
//
// Initially each edge is its own path. A flip of edge f = (a, b) in the quadrilateral a d b c
// (flip_edge's names) replaces f in every path by a -> c -> b, two sides of the quadrilateral
// that the flip keeps: the triangle (a, b, c) is a disk, so the two are homotopic rel endpoints
// (the other side, a -> d -> b, would do as well). Immediate backtracking g, twin(g) is cancelled,
// which keeps the paths reduced (a reduced edge path is as short as its class allows locally).
//
// On a closed surface whose final metric is flat or hyperbolic without cone points, each such
// class holds exactly one geodesic, whose length is the distance between the endpoints of the
// path developed into the plane or the hyperbolic plane (developed_path_length).
#pragma once

#include "erlangen/flow/intrinsic_delaunay.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <Eigen/Core>

#include <vector>

namespace erlangen {

struct EdgePaths {
  // Per input edge e: halfedges of the current triangulation, consecutive ones head to tail,
  // from the tail of the input's halfedge 2e to its head.
  std::vector<std::vector<Index>> halfedges;
};

// The paths of a triangulation's `edge_count` edges after `flips` (in order, from that
// triangulation on). An index edge -> paths through it makes each flip cost only its
// occurrences.
EdgePaths track_edge_paths(Index edge_count, const std::vector<EdgeFlip>& flips);

// The vertices of `path` developed from its tail at the origin, its first halfedge along the
// positive x axis: (x, y, 1) in the plane, hyperboloid points (x, y, t) in the hyperbolic plane.
std::vector<Eigen::Vector3d> developed_path(const HalfedgeMesh& triangulation, const EdgeData<double>& lengths,
                                            const std::vector<Index>& path, Background background);

// The length of the geodesic homotopic rel endpoints to `path`, a path of halfedges of
// `triangulation` with `lengths` (flat or hyperbolic, angle sum 2 pi at the path's inner
// vertices): the path is developed edge by edge, turning at each inner vertex through the corners
// from the incoming edge to the outgoing one, and the distance between its developed ends taken.
double developed_path_length(const HalfedgeMesh& triangulation, const EdgeData<double>& lengths,
                             const std::vector<Index>& path, Background background);

}  // namespace erlangen
