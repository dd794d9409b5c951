#include "erlangen/core/quad.hpp"

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <cfloat>
#include <algorithm>
#include <cmath>
#include <type_traits>

namespace erlangen {
namespace {

template <typename Real>
using Frame = Eigen::Matrix<Real, 3, 3>;

// In the working precision: a long double rotation would leave a quad frame twenty out off the
// group by 1e-19 e^40.
template <typename Real>
Frame<Real> rotation(Real theta) {
  Real c, s;
  if constexpr (std::is_same_v<Real, Quad>) c = cosq(theta), s = sinq(theta);
  else c = std::cos(theta), s = std::sin(theta);
  Frame<Real> m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

// A frame at distance d from the origin, its vertex at angle 0.7 and turned by -2.1.
template <typename Real>
Frame<Real> frame_far_out(Quad d) {
  return rotation<Real>(Real(0.7L)) * lorentz_translation_x(d).cast<Real>() * rotation<Real>(Real(-2.1L));
}

template <typename Real>
long double max_abs(const Frame<Real>& m) {
  return Frame<long double>(m.template cast<long double>()).cwiseAbs().maxCoeff();
}

template <typename Real>
long double off_group(const Frame<Real>& f) {
  const Frame<Real> J = Eigen::Matrix<Real, 3, 1>(1, 1, -1).asDiagonal();
  return max_abs<Real>(f.transpose() * J * f - J);
}

// How far apart the Klein coordinates of two frames' vertices (column 2) are: what the projection
// must keep.
template <typename Real>
long double klein_distance(const Frame<Real>& f, const Frame<Real>& g) {
  const Real dx = f(0, 2) / f(2, 2) - g(0, 2) / g(2, 2), dy = f(1, 2) / f(2, 2) - g(1, 2) / g(2, 2);
  return std::max(std::abs(static_cast<long double>(dx)), std::abs(static_cast<long double>(dy)));
}

TEST(LorentzInverse, InvertsAFrameTwentyOutToQuadPrecision) {
  const QuadFrame f = frame_far_out<Quad>(20);
  ASSERT_GT(double(f(2, 2)), 1e8);  // cosh 20 = 2.4e8
  // Exact on the group up to the products' rounding, eps_quad e^(2d) = 4.5e-17 (observed 8.7e-18).
  EXPECT_LT(max_abs<Quad>(lorentz_inverse(f) * f - QuadFrame::Identity()), 1e-16);
  EXPECT_LT(max_abs<Quad>(f * lorentz_inverse(f) - QuadFrame::Identity()), 1e-16);
}

// Twenty out, relative perturbations of 1e-30 in two entries (as a development leaves) cost the
// sign-change inverse ~1e-30 e^(2d) (observed 8.8e-14); projected back, the frame inverts as an
// exact one (3.5e-18).
TEST(LorentzInverse, IsExactOnANearLorentzFrameTwentyOutOnceProjected) {
  QuadFrame f = frame_far_out<Quad>(20);
  f(0, 0) *= 1 + Quad(1e-30);
  f(2, 1) *= 1 - Quad(1e-30);
  const QuadFrame I = QuadFrame::Identity();
  EXPECT_GT(max_abs<Quad>(lorentz_inverse(f) * f - I), 1e-14);
  const QuadFrame p = lorentz_projected(f);
  EXPECT_LT(off_group<Quad>(p), 1e-16);
  EXPECT_LT(max_abs<Quad>(lorentz_inverse(p) * p - I), 1e-16);
  EXPECT_GT(double(p.determinant()), 0.0);
  // The vertex keeps its ray: its Klein coordinates to quad rounding (read in double here).
  EXPECT_LT(klein_distance<Quad>(p, f), 1e-30);
}

// What the layout does: a long double frame five out, off the group by ~1e-12 as the 1M-face
// genus 2's seams were (here 4.1e-11), projected onto it to eps_ld e^(2d) = 2.4e-15 (observed
// 4.4e-16), its vertex not moved.
TEST(LorentzProjection, PutsALongDoubleFrameBackOnTheGroupKeepingItsVertex) {
  Frame<long double> f = frame_far_out<long double>(5);
  f(0, 0) *= 1 + 3e-15L;
  f(1, 2) *= 1 - 2e-15L;  // moves the vertex: its ray is then this one's
  f(2, 1) *= 1 + 5e-15L;
  ASSERT_GT(off_group<long double>(f), 1e-13);
  const Frame<long double> p = lorentz_projected(f);
  EXPECT_LT(off_group<long double>(p), 4 * LDBL_EPSILON * f(2, 2) * f(2, 2));
  EXPECT_GT(p.determinant(), 0.0L);
  EXPECT_GT(p(2, 2), 0.0L);
  EXPECT_LT(klein_distance<long double>(p, f), 4 * LDBL_EPSILON);
  // A frame on the group to its rounding moves by no more than that times its size.
  const Frame<long double> on = frame_far_out<long double>(5);
  EXPECT_LT(max_abs<long double>(lorentz_projected(on) - on),
            2 * off_group<long double>(on) * on(2, 2) + 16 * LDBL_EPSILON * on(2, 2));
}

}  // namespace
}  // namespace erlangen
