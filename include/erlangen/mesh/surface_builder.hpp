// From a file's raw triangles to a HalfedgeMesh every algorithm can trust, or a one-line error that
// names the problem and where it is. Safe, obvious repairs are made and reported as warnings:
// faces of an orientable but inconsistently oriented surface are re-oriented (the majority
// orientation of each component is kept) and unreferenced vertices are dropped.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/polygon_soup.hpp"

#include <optional>
#include <string>
#include <vector>

namespace erlangen {

struct SurfaceBuildOptions {
  // Which connected component to keep when there are several: none given means the mesh must
  // have exactly one; components are numbered from 0 by decreasing face count.
  std::optional<Index> component;
  bool largest_component = false;
  // Refuse zero-area faces; off when the metric comes from elsewhere (e.g. --lengths).
  bool reject_degenerate_faces = true;
  // How the caller's user chooses a component, ending the message for a mesh with several: the
  // library speaks of its option, the CLI names its flag ("--component N ..."), the Python
  // module its keyword.
  std::string component_choice_hint = "the component option: a number (0 is the largest) or 'largest'";
};

// "largest" or a component number (the CLI's --component, the Python module's component=).
// \throw std::invalid_argument "a component is a number (0 is the largest) or 'largest', not 'x'"
SurfaceBuildOptions component_choice_from_string(const std::string& text);

struct Surface {
  std::string source;
  HalfedgeMesh mesh;
  std::vector<Vec3> positions;        // per mesh vertex
  std::vector<Index> input_vertex;    // mesh vertex -> vertex of the file
  std::vector<Index> input_triangle;  // mesh face -> triangle of the PolygonSoup
  std::vector<std::string> warnings;
};

// Checks, in this order: faces present, no face repeating a vertex, no duplicate faces, no edge
// with more than two faces, one component (or the chosen one), orientability, every vertex a
// single fan, and (optionally) no zero-area face.
// \throw TopologyError or GeometryError with a message "FILE[:LINE]: face N ..." or
//        "FILE: vertex N ..." (0-based indices of the file's faces and vertices).
Surface build_surface(const PolygonSoup& soup, const SurfaceBuildOptions& options = {});

}  // namespace erlangen
