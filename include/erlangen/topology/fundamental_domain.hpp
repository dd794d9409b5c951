// The fundamental domain: the surface cut along a canonical basis, a disk whose boundary is the
// polygon a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1 (paper §2.4, Figure 2; §4.1 step 1).
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/topology/canonical_basis.hpp"

#include <string>
#include <vector>

namespace erlangen {

struct DomainSide {
  std::string label;      // "a1", "b1", "a1^-1", ...
  int loop = 0;           // index into CanonicalBasis::loops
  bool reversed = false;  // true for the "^-1" sides
  // Interior halfedges of the disk along this side, counter-clockwise (the disk on their left),
  // from one copy of the base vertex to the next.
  std::vector<Index> halfedges;
  int partner = -1;  // the side glued to this one (a1 <-> a1^-1)
};

struct FundamentalDomain {
  HalfedgeMesh disk;
  std::vector<Index> surface_vertex;    // disk vertex -> vertex of the refined surface
  std::vector<Index> surface_halfedge;  // disk halfedge -> halfedge of the refined surface
  // Disk face f is face f of the refined surface (CanonicalBasis::refined.input_face maps on).
  std::vector<DomainSide> sides;  // 4g, in counter-clockwise boundary order from a1
};

// Cuts the refined surface along the basis. Precondition: basis.status == Ok.
// \throw std::invalid_argument when it is not, or when the cut is not a disk with 4g sides
//        (which a verified basis rules out).
FundamentalDomain fundamental_domain(const CanonicalBasis& basis);

// The boundary word of the domain, its side labels joined by single spaces.
std::string boundary_word(const FundamentalDomain& domain);

// The domain's boundary vertices (of `disk`) in counter-clockwise order, from the first side's start.
std::vector<Index> boundary_cycle(const FundamentalDomain& domain);

}  // namespace erlangen
