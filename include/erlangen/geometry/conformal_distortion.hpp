// How far a map between two metrics on the same triangulation is from conformal, measured two
// ways: per-corner angle errors (what a smooth conformal map preserves, and a discrete one only in
// the limit of refinement), and length cross ratios (what discrete conformal equivalence by vertex
// scaling preserves exactly: lambda~_ij - lambda_ij = u_i + u_j holds for some u if and only if
// every edge keeps its length cross ratio, on a simply connected surface; Springborn, Schröder and
// Pinkall 2008, §2).
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

struct AngleDistortion {  // radians, over every corner of every face
  double mean = 0;
  double max = 0;
  double rms = 0;
};

// |angle under `lengths` - angle under `reference`| per corner (Euclidean triangles).
AngleDistortion corner_angle_distortion(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                        const EdgeData<double>& lengths);

// max over interior edges of |ln lcr~ - ln lcr|, where for the edge ij between faces ijk and jil
// lcr_ij = (l_il l_jk) / (l_lj l_ki).
double max_log_cross_ratio_change(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                  const EdgeData<double>& lengths);
// The same over the interior edges e with compared[e] != 0 (one entry per edge).
double max_log_cross_ratio_change(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                  const EdgeData<double>& lengths, const std::vector<char>& compared);

}  // namespace erlangen
