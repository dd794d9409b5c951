// The affine atlas of a flat torus (paper §5.2): charts with coordinates in the plane whose
// transition maps are translations, seen in the real projective plane as the 3x3 matrices
// [[1, 0, tx], [0, 1, ty], [0, 0, 1]] acting on (x, y, 1).
//
// Charts are sets of faces of the fundamental domain, each placed by a deck translation: the
// domain itself; for each side pair X, X^-1 the faces touching side X and those touching X^-1
// translated by T_X onto it (an open neighbourhood of the loop X minus the base vertex); and the
// faces around every copy of the base vertex, translated to one corner. A surface vertex gets a
// coordinate in a chart only when all its placed copies there agree (so each chart is injective
// on vertices); a chart covers the faces whose three vertices it has, with positive orientation,
// and folds where such a face is laid out with orientation <= 0. Coordinates and the orientation
// test are in the precision of the positions given (a quad development keeps faces e^-38 of the
// domain's size, which double coordinates flatten); the coordinates are rounded to double only
// for the output.
// Transitions are grouped per overlap component, i.e. per lattice vector: where two charts share a
// vertex, coordinate_j - coordinate_i is m w1 + n w2 for integers (m, n), verified on every
// shared vertex.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/layout/flat_layout.hpp"
#include "erlangen/structure/flat_lattice.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace erlangen {

struct AffineChart {
  std::string name;                          // "domain", "side a1", "side b1", "corner"
  std::vector<Index> vertices;               // surface vertices with a coordinate here
  std::vector<Eigen::Vector2d> coordinates;  // parallel to `vertices`
  std::vector<Index> faces;                  // surface faces covered
  std::vector<Index> folded_faces;           // faces with all three vertices here but orientation <= 0
};

struct AffineTransition {
  int from = 0, to = 0;                    // chart indices
  std::array<long long, 2> lattice{0, 0};  // (m, n): the translation m w1 + n w2
  Eigen::Matrix3d matrix;                  // coordinate_to = matrix * coordinate_from (z = 1)
  Index shared_vertices = 0;
  double max_residual = 0;  // relative to |w1|
};

struct AffineAtlas {
  std::vector<AffineChart> charts;
  std::vector<AffineTransition> transitions;
  double max_transition_residual = 0;  // max over transitions, relative to |w1|
  Index uncovered_faces = 0;           // surface faces in no chart (0 for a valid atlas)
  Index first_uncovered_face = kInvalidIndex;
  Index folded_faces = 0;  // sum over charts of their folded faces (0 for a valid atlas)
  Index first_folded_face = kInvalidIndex;
  // Ok when no face is uncovered or folded, otherwise PrecisionLost naming the counts.
  Outcome outcome() const;
};

// `position` per disk vertex (a flat development of the domain) and the lattice computed from it.
AffineAtlas affine_atlas(const FundamentalDomain& domain, const std::vector<Eigen::Vector2d>& position,
                         const FlatLattice& lattice);
AffineAtlas affine_atlas(const FundamentalDomain& domain, const std::vector<QuadPoint2>& position,
                         const FlatLattice& lattice);

}  // namespace erlangen
