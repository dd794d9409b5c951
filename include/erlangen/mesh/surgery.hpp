// Cutting and gluing: a mesh cut open along a set of edges, the double cover of a surface with
// boundary, and connected components. Each result keeps a map back to the mesh it came from.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

struct CutMesh {
  HalfedgeMesh mesh;
  std::vector<Index> original_vertex;    // cut vertex -> vertex of the input mesh
  std::vector<Index> original_halfedge;  // cut halfedge -> halfedge of the input mesh
  // Face f of the cut mesh is face f of the input mesh.
};

// Cuts `mesh` open along the edges marked in `cut`: every marked interior edge becomes two
// boundary edges, and each vertex is split into one copy per wedge of faces between marked
// edges (or boundary). Faces keep their indices.
CutMesh cut_along_edges(const HalfedgeMesh& mesh, const EdgeData<char>& cut);

struct DoubleCover {
  HalfedgeMesh mesh;
  std::vector<Index> original_vertex;  // double vertex -> vertex of the input
  std::vector<Index> original_face;    // double face -> face of the input
  std::vector<Index> original_edge;    // double edge -> edge of the input
  std::vector<char> face_is_mirror;    // 1 for the faces of the reversed copy
  Index original_face_count = 0;       // faces [0, n) are the original half, [n, 2n) the mirror
};

// Two copies of a surface with boundary, the second with reversed orientation, glued along their
// boundaries: a closed orientable surface of genus 2g + b - 1. Boundary vertices are shared by
// both copies. \throw TopologyError when the mesh has no boundary.
DoubleCover double_cover(const HalfedgeMesh& mesh);

// The interior halfedges along boundary loop `loop` (the twins of its boundary halfedges), in
// counter-clockwise order around the surface they bound (against the loop's next()).
std::vector<Index> boundary_loop_interior_halfedges(const HalfedgeMesh& mesh, Index loop);

// Face labels 0..n-1 of the edge-connected components of a mesh.
FaceData<Index> connected_components(const HalfedgeMesh& mesh, Index* component_count = nullptr);

// The last face reached by a breadth-first search over faces from those on the boundary: far
// from every boundary edge. Layouts start there, where their frames are most accurate. A closed
// mesh gives face 0.
Index central_face(const HalfedgeMesh& disk);

}  // namespace erlangen
