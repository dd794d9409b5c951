// The routes of the canonical basis through the disk its walls leave (canonical_basis.cpp):
// frontier paths, which keep to the middle between two arcs of a region's boundary, and the two
// uses made of them, the starting system's rays from the base and the cut-and-paste diagonals.
// Both keep loops apart without a linear solve; a Tutte chord (Refiner::chord) or straight rays
// (Refiner::straight_ray) are the fallbacks. Internal to src/topology.
#pragma once

#include "canonical_basis_refiner.hpp"
#include "canonical_basis_schema.hpp"

#include <functional>
#include <utility>
#include <vector>

namespace erlangen::basis_detail {

// A path through the middle of a region of the disk the walls leave, found without a linear
// solve. The region's boundary is split into two arcs, given by `seeds`: halfedges from a
// boundary vertex into the region with the arc (1 or 2) of their tail. One multi-source
// Dijkstra labels every free vertex by the arc nearer to it, and the path is a shortest path
// through free vertices, from one of the `sources` (halfedges leaving the start) to one of the
// `targets` (halfedges entering the end), in which a step onto a vertex off the frontier between
// the two labels costs kOffFrontier times its length. The frontier joins the two points where
// the arcs meet as far from both arcs as the region allows, which keeps successive loops apart
// as a Tutte chord does, for two Dijkstra runs instead of a cut and a sparse factorization of
// the whole disk. Empty when no free path joins the ends.
std::vector<Index> frontier_path(Refiner& R, const std::vector<std::pair<Index, char>>& seeds,
                                 const std::vector<Index>& sources, const std::vector<Index>& targets);

// The halfedges leaving tail(first) strictly between wall halfedge `first` and the next wall
// counter-clockwise: the wedge of faces on the left of `first`.
std::vector<Index> wedge_after(const Refiner& R, Index first);

// The diagonal's path through a band of the disk along its near arc only. The disk a high-genus
// system leaves is thin (most of its vertices are within a few rings of a side), so a
// labelling from both arcs at once, even one that stops when the near arc's part is complete,
// reaches most of the disk: the far arc is most of the boundary. Here the region is the band of
// free vertices within `width` rings of the near arc (`near_seeds`, halfedges from its vertices
// into the disk), the far arc is whatever other side borders the band (a blocked neighbour other
// than the base, reached by a halfedge that is not a near seed), and vertices outside the band
// count as the far arc's: where the true frontier lies beyond the band, the band's edge stands
// in for it. Labelling, frontier and search then cost the band, O(width * near arc). Empty when
// the band holds no path between the corners.
std::vector<Index> banded_frontier_path(Refiner& R, Index base, const std::vector<Index>& near_seeds,
                                        const std::vector<Index>& sources, const std::vector<Index>& targets,
                                        int width);

// A diagonal of the disk the loops leave, from corner i to corner j of schema `s`: the frontier
// path between arc 1, the sides from corner i to corner j, and arc 2, the others. Tried first in
// a band along arc 1 (banded_frontier_path), then over the whole disk.
std::vector<Index> medial_diagonal(Refiner& R, Index base, const std::vector<std::vector<Index>>& loops,
                                   const Schema& s, int i, int j);

// Disjoint rays from the base, inside the disk the walls leave, to `count` corners in the order
// of the disk's boundary (corner(k): a halfedge leaving a boundary vertex, the corner being the
// wedge of faces between walls that holds its face; asked afresh after each ray since raising
// splits edges), each raised as a wall when found. The first is a shortest path. Every later one bisects a
// region between two rays: it runs along the frontier path from the base to the corner in the
// middle of the region's pending corners, arc 1 being the boundary before that corner, arc 2
// the boundary after it. Bisecting keeps the two arcs of every region comparable, so the rays
// spread out from the base as the straight rays of a Tutte embedding do, without its solve.
std::vector<std::vector<Index>> medial_rays(Refiner& R, Index base, int count, const std::function<Index(int)>& corner);

}  // namespace erlangen::basis_detail
