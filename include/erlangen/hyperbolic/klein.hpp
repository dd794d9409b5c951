// Möbius maps of the Poincaré disk as projective maps of the Klein disk.
//
// Gu, Luo, Yau, Computing surface hyperbolic structure and real projective structure, §2.5.2 and
// §5.3: τ = β ∘ φ ∘ β⁻¹ is a real projective map. Derivation and the check of the paper's closed
// form are in docs/klein-model.md.
//
// Klein points are homogeneous vectors (x, y, w) ∝ (k, 1). They are the points of the hyperboloid
// X = (2z, 1+|z|²)/(1−|z|²) of the Poincaré point z, projectivized, so the Klein matrix of φ is the
// Lorentz matrix of φ under the standard two-to-one homomorphism SU(1,1) → SO⁺(2,1): with
// [[a, b], [b̄, ā]] acting on spinors (z1, z2), (2 z1 z̄2, |z1|² + |z2|²) transforms linearly, giving
//   [ Re(a²+b²)   Im(b²−a²)   2 Re(ab) ]
//   [ Im(a²+b²)   Re(a²−b²)   2 Im(ab) ]
//   [ 2 Re(ab̄)   −2 Im(ab̄)   |a|²+|b|² ].
// The result has det 1, preserves x² + y² − w², and has positive bottom-right entry
// (so maps w > 0 on the disk to w > 0): it is in SO⁺(2,1), and it does not depend on the sign of
// the SU(1,1) lift.
#pragma once

#include "erlangen/hyperbolic/mobius.hpp"

#include <Eigen/Core>

namespace erlangen::hyperbolic {

// The SO⁺(2,1) matrix of φ acting on (x, y, w)ᵀ.
Eigen::Matrix3d klein_matrix(const Mobius& phi);

// The Möbius map of an SO⁺(2,1) matrix (any positive or negative multiple of one; scaled to
// det 1 and the sign chosen so that the bottom-right entry is positive). Inverse of klein_matrix
// up to the sign of the lift.  Throws std::invalid_argument when M is singular.
Mobius mobius_from_klein(const Eigen::Matrix3d& m);

// (x, y, 1).
Eigen::Vector3d homogeneous(const KleinPoint& p);
// (x/w, y/w); throws std::invalid_argument when w = 0.
KleinPoint dehomogenize(const Eigen::Vector3d& v);
// Applies a Klein matrix to a Klein point.
KleinPoint apply(const Eigen::Matrix3d& m, const KleinPoint& p);

// The paper's closed form (§5.3) exactly as printed: τ = (1/λ)·O·T, λ = x0² + y0² − 1, O the
// rotation by θ, T = [[1+x0²−y0², 2x0y0, −2x0], [2x0y0, 1−x0²+y0², −2y0], [2x0, 2y0, −1−x0²−y0²]].
// It is NOT the Klein matrix of e^{iθ}(z − z0)/(1 − z̄0 z): it equals klein_matrix of
// −e^{iθ}(z − z0)/(1 − z̄0 z), i.e. the rotation by θ + π (the last row of T has the wrong sign;
// tests/hyperbolic/klein_test.cpp checks this). Kept for the record.
Eigen::Matrix3d paper_klein_matrix_as_printed(const PaperMobius& p);
// The corrected closed form: (1/(1 − |z0|²))·O·T' with T' = T with its last row negated. Equals
// klein_matrix(Mobius::from_paper(p)).
Eigen::Matrix3d paper_klein_matrix_corrected(const PaperMobius& p);

// The Lorentz form diag(1, 1, −1).
Eigen::Matrix3d lorentz_form();

}  // namespace erlangen::hyperbolic
