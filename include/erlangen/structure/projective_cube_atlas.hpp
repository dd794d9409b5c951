// The real projective atlas of a spherical structure (paper §5.1, Fig. 10): the sphere covered by
// six charts, the central projections onto the tangent planes at +-x, +-y, +-z. In homogeneous
// coordinates chart k is the linear map P_k = [t1; t2; e] (e the chart's axis, t1, t2 a tangent
// basis with t1 x t2 = e), dehomogenized: (t1.p, t2.p) / (e.p), defined and injective on the open
// hemisphere e.p > 0. Transitions are therefore the 3x3 signed permutation matrices
// P_k P_j^T (up to scale): projective maps of RP^2, as the paper's structure requires.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace erlangen {

struct CubeChart {
  std::string name;                                          // "+x", "-x", "+y", "-y", "+z", "-z"
  Vec3 axis = Vec3::Zero();                                  // e
  Eigen::Matrix3d projection = Eigen::Matrix3d::Identity();  // P = [t1; t2; e]
  std::vector<Index> faces;                                  // the faces this chart covers
  Index vertex_count = 0;                                    // vertices of those faces
  Index flipped_faces = 0;  // faces whose projection is clockwise (0: locally injective)
};

struct ChartTransition {
  int from = 0, to = 0;                              // chart indices
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();  // P_to P_from^T
  Index shared_vertices = 0;
  // max over shared vertices of |dehomogenize(matrix (x_from, 1)) - x_to| / max(1, |x_to|).
  double max_residual = 0;
};

struct ProjectiveCubeAtlas {
  std::array<CubeChart, 6> charts;
  FaceData<int> face_chart;                  // which chart covers each face
  std::vector<ChartTransition> transitions;  // every pair of charts sharing a vertex, from < to
  double max_transition_residual = 0;
};

// (t1.p, t2.p) / (e.p).
Eigen::Vector2d chart_coordinates(const CubeChart& chart, const Vec3& p);

// Each face goes to the chart maximizing the smallest e.p over its vertices (for small faces:
// the cube face its centre projects to), so every vertex of a chart's faces lies in its open
// hemisphere. \throw GeometryError when some face has no chart whose open hemisphere holds all
// its vertices (a face spanning a quarter of the sphere or more).
ProjectiveCubeAtlas projective_cube_atlas(const HalfedgeMesh& mesh, const std::vector<Vec3>& sphere_positions);

}  // namespace erlangen
