// The surface itself, shaded, with the canonical loops drawn in labelled colours (paper Fig. 2
// left): an orthographic view, Lambert shading, faces painted back to front (painter's
// algorithm), each loop edge painted just in front of the faces beside it so that loops behind
// a handle stay hidden; large meshes as one z-buffered image with the visible loop edges on top.
// Back faces are culled (the surface is closed).
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/polygon_soup.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/topology/homotopy_basis.hpp"

#include <string>
#include <vector>

namespace erlangen::render {

struct SurfaceFigureOptions {
  Eigen::Vector3d view_direction{0.35, -1.0, 0.9};  // from the surface towards the viewer
  Eigen::Vector3d light_direction{0.3, -0.5, 1.0};  // towards the light
  int width = 1000, height = 800;                   // pixels
  // Above this many front faces the surface is drawn as one z-buffered image instead of one
  // polygon per face (painting a million polygons takes seconds, and the SVG would be huge).
  Index max_vector_faces = 20000;
};

// `positions`: per vertex of `mesh`; `loops` on `mesh`, named by `names` (drawn in
// categorical_color(i) and labelled, with a legend); `base_vertex` marked.
// \throw std::invalid_argument when positions do not fit the mesh or names the loops.
Scene surface_figure(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                     const std::vector<SurfaceLoop>& loops, const std::vector<std::string>& names, Index base_vertex,
                     const SurfaceFigureOptions& options = {});

}  // namespace erlangen::render
