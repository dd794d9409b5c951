#include "erlangen/flow/ricci_flow.hpp"

#include "erlangen/flow/quad_polish.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_meshes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace erlangen {
namespace {

struct Input {
  Surface surface;
  EdgeData<double> lengths;
};

Input genus_surface(int genus, long faces) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = genus;
  options.target_faces = faces;
  Input in{build_surface(generate_surface(options)), {}};
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

Input torus(int n, int m) {
  Input in{build_surface(test::grid_torus(n, m)), {}};
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

// A point near the solution but away from it, where all derivatives are generic.
Eigen::VectorXd perturbed_start(const HalfedgeMesh& mesh, const CirclePacking& packing, Background bg) {
  FlowOptions options;
  options.max_iterations = 1;
  const FlowResult one = circle_packing_flow(mesh, packing, bg, options);
  Eigen::VectorXd u(mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v) u[v] = one.u[v] * (1 + 0.05 * std::sin(3.0 * v));
  return u;
}

void expect_hessian_matches_finite_differences(const Input& in, Background bg) {
  const HalfedgeMesh& mesh = in.surface.mesh;
  const CirclePacking packing = fit_circle_packing(mesh, in.lengths);
  const CirclePackingProblem problem(mesh, packing.phi, bg);
  const Eigen::VectorXd u = perturbed_start(mesh, packing, bg);
  const Eigen::MatrixXd H = Eigen::MatrixXd(problem.hessian(u));
  const double h = 1e-6;
  double worst = 0;
  for (Index j = 0; j < mesh.vertex_count(); j += std::max<Index>(1, mesh.vertex_count() / 40)) {
    Eigen::VectorXd up = u, down = u;
    up[j] += h, down[j] -= h;
    const Eigen::VectorXd column = (problem.curvature(up) - problem.curvature(down)) / (2 * h);
    worst = std::max(worst, (column - H.col(j)).cwiseAbs().maxCoeff() / H.col(j).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * H.cwiseAbs().maxCoeff());
}

TEST(CirclePackingFlow, HyperbolicHessianIsTheJacobianOfTheCurvature) {
  expect_hessian_matches_finite_differences(genus_surface(2, 1200), Background::Hyperbolic);
}

TEST(CirclePackingFlow, EuclideanHessianIsTheJacobianOfTheCurvature) {
  expect_hessian_matches_finite_differences(torus(12, 8), Background::Euclidean);
}

TEST(CirclePackingFlow, HyperbolicHessianIsPositiveDefinite) {
  const Input in = genus_surface(2, 1200);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const CirclePackingProblem problem(in.surface.mesh, packing.phi, Background::Hyperbolic);
  const Eigen::VectorXd u = perturbed_start(in.surface.mesh, packing, Background::Hyperbolic);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(problem.hessian(u)));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-6 * eig.eigenvalues().maxCoeff());
}

TEST(CirclePackingFlow, EuclideanHessianHasOnlyTheScaleNullSpace) {
  const Input in = torus(12, 8);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const CirclePackingProblem problem(in.surface.mesh, packing.phi, Background::Euclidean);
  const Eigen::VectorXd u = perturbed_start(in.surface.mesh, packing, Background::Euclidean);
  const Eigen::MatrixXd H(problem.hessian(u));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
  const double top = eig.eigenvalues().maxCoeff();
  EXPECT_LT(std::abs(eig.eigenvalues()[0]), 1e-10 * top);
  EXPECT_GT(eig.eigenvalues()[1], 1e-6 * top);
  EXPECT_LT((H * Eigen::VectorXd::Ones(H.rows())).cwiseAbs().maxCoeff(), 1e-10 * top);
}

void expect_quadratic_tail(const std::vector<FlowIterate>& history) {
  // The observed order of convergence log(e_{k+1}) / log(e_k) of full Newton steps from an error
  // below 1e-2 (and above rounding): 2 for quadratic convergence, 1 for linear; require >= 1.6.
  int checked = 0;
  for (std::size_t i = 1; i < history.size(); ++i) {
    const double before = history[i - 1].max_curvature_error, after = history[i].max_curvature_error;
    if (before < 1e-2 && before > 1e-7 && history[i].step == 1.0) {
      EXPECT_GE(std::log(after) / std::log(before), 1.6) << "step " << i << ": " << before << " -> " << after;
      ++checked;
    }
  }
  EXPECT_GE(checked, 1);
}

TEST(CirclePackingFlow, NewtonConvergesQuadraticallyToTheGaussBonnetArea) {
  for (int genus : {2, 3}) {
    const Input in = genus_surface(genus, 3000);
    const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
    const FlowResult r = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
    ASSERT_TRUE(r.converged()) << r.reason;
    EXPECT_LE(r.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
    EXPECT_LT(r.iterations, 20);
    // At zero curvature the hyperbolic area is exactly 4 pi (g - 1) (area from L'Huilier, not
    // from the angle defect, so this is an independent check).
    EXPECT_NEAR(r.total_area, 4 * std::numbers::pi * (genus - 1), 1e-8);
    expect_quadratic_tail(r.history);
    // The energy decreases monotonically.
    for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i].energy, r.history[i - 1].energy);
  }
}

TEST(CirclePackingFlow, EuclideanFlowFlattensATorus) {
  const Input in = torus(24, 12);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult r = circle_packing_flow(in.surface.mesh, packing, Background::Euclidean, {});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_LE(r.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
  expect_quadratic_tail(r.history);
}

TEST(CirclePackingFlow, GradientDescentAndNewtonReachTheSameMetric) {
  const Input in = genus_surface(2, 1200);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult newton = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  FlowOptions gradient;
  gradient.method = FlowMethod::Gradient;
  gradient.tolerance = 1e-9;
  const FlowResult descent = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, gradient);
  ASSERT_TRUE(newton.converged()) << newton.reason;
  ASSERT_TRUE(descent.converged()) << descent.reason;
  EXPECT_GT(descent.iterations, 5 * newton.iterations);
  double worst = 0;
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e)
    worst = std::max(worst, std::abs(descent.lengths[e] - newton.lengths[e]) / newton.lengths[e]);
  EXPECT_LT(worst, 1e-6);
}

TEST(CirclePackingFlow, UniformRescalingGivesTheSameHyperbolicMetric) {
  Input in = genus_surface(2, 1500);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult a = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  for (double& l : in.lengths) l *= 7.25;
  const CirclePacking scaled = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult b = circle_packing_flow(in.surface.mesh, scaled, Background::Hyperbolic, {});
  ASSERT_TRUE(a.converged() && b.converged());
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e) EXPECT_NEAR(b.lengths[e], a.lengths[e], 1e-9 * a.lengths[e]);
}

TEST(CirclePackingFlow, ReusedFactorizationsReachTheSameMetricAsPlainNewton) {
  // Inexact Newton (conjugate gradients preconditioned by an earlier factorization) against a
  // factorization at every step: the same metric to rounding, in fewer factorizations, and the
  // quadratic tail kept (the forcing term follows max |K|).
  const Input in = genus_surface(2, 6000);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  FlowOptions plain;
  plain.reuse_cg_iterations = 0;
  const FlowResult a = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, plain);
  const FlowResult b = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  ASSERT_TRUE(a.converged() && b.converged());
  EXPECT_EQ(a.cg_iterations, 0);
  EXPECT_EQ(a.factorizations, a.iterations);  // the polish step reuses the last factor
  EXPECT_GT(b.cg_iterations, 0);
  EXPECT_LT(b.factorizations, a.factorizations);
  EXPECT_LE(b.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e)
    EXPECT_NEAR(b.lengths[e], a.lengths[e], 1e-10 * a.lengths[e]);
  expect_quadratic_tail(b.history);
  std::printf("plain Newton: %d steps, %d factorizations; reusing: %d steps, %d factorizations, %d CG iterations\n",
              a.iterations, a.factorizations, b.iterations, b.factorizations, b.cg_iterations);
}

TEST(CirclePackingFlow, BuiltinGenusTwoToSixConverge) {
  for (int genus = 2; genus <= 6; ++genus) {
    SCOPED_TRACE("genus " + std::to_string(genus));
    const Input in = genus_surface(genus, 1500 * genus);
    const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
    const FlowResult r = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
    ASSERT_TRUE(r.converged()) << r.reason;
    // Gauss-Bonnet for the discrete metric: area = 4 pi (g - 1) + sum of K, so the excess is
    // bounded by V max |K| (the flow's stopping point) plus the area sum's own rounding.
    const double area = 4 * std::numbers::pi * (genus - 1);
    const double bound =
        in.surface.mesh.vertex_count() * r.max_curvature_error + 64 * std::numeric_limits<double>::epsilon() * area;
    EXPECT_NEAR(r.total_area, area, bound);
    std::printf("genus %d: area excess %.3g, bound %.3g\n", genus, r.total_area - area, bound);
  }
}

// double(2 pi) is 2.45e-16 short of 2 pi: a curvature 2 pi - angle sum with it would leave a
// true curvature of +2.45e-16 at every vertex of the converged metric, summed by the layout over
// the domain (genus 2 at 1M faces: paired sides 1e-9 apart). Directly: the flow's curvature at
// its solution against the same lengths' curvature in quadruple precision differs by rounding
// only, ~sqrt(V) 3e-16 summed, where the bias summed to exactly V 2.45e-16. Then the metric's own
// two measures of it: the sum of the quadruple K, and the area's excess over Gauss-Bonnet's
// 4 pi (g - 1) (L'Huilier's area, not the angle defect). Both were ~1.0 V 2.45e-16 with the bias;
// without it the flow's smooth residual remains (it stops once max |K| <= 1e-14), measured 0.10
// and 0.31 V 2.45e-16 here, ~0.06 at 50k vertices.
TEST(CirclePackingFlow, HyperbolicMetricCarriesNoAngleSumBias) {
  constexpr double kTwoPiLow = 2.4492935982947064e-16;  // 2 pi - double(2 pi)
  for (int genus : {2, 3}) {
    SCOPED_TRACE("genus " + std::to_string(genus));
    const Input in = genus_surface(genus, 8000);
    const HalfedgeMesh& mesh = in.surface.mesh;
    const CirclePacking packing = fit_circle_packing(mesh, in.lengths);
    const FlowResult r = circle_packing_flow(mesh, packing, Background::Hyperbolic, {});
    ASSERT_TRUE(r.converged()) << r.reason;
    const CirclePackingProblem problem(mesh, packing.phi, Background::Hyperbolic);
    const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(r.u.values.data(), mesh.vertex_count());
    const Eigen::VectorXd k_double = problem.curvature(u);
    const EdgeData<double> l = problem.lengths(u);
    EdgeData<Quad> lengths(mesh, Quad(0));
    for (Index e = 0; e < mesh.edge_count(); ++e) lengths[e] = l[e];
    const VertexData<Quad> k = hyperbolic_curvature(mesh, lengths);
    Quad sum = 0, sum_abs = 0, rounding = 0, rounding_abs = 0;
    for (Index v = 0; v < mesh.vertex_count(); ++v) {
      sum += k[v], sum_abs += fabsq(k[v]);
      rounding += k_double[v] - k[v], rounding_abs += fabsq(k_double[v] - k[v]);
    }
    const double bias = mesh.vertex_count() * kTwoPiLow;
    EXPECT_LT(std::abs(double(rounding)), 0.25 * bias);  // measured 0.014 and 0.074; the bias gave 1.0
    EXPECT_GT(double(rounding_abs), 0.25 * bias);        // not vacuous: the rounding is there, unbiased
    const double area_excess = r.total_area - 4 * std::numbers::pi * (genus - 1);
    EXPECT_LT(std::abs(double(sum)), 0.5 * bias);
    EXPECT_LT(std::abs(area_excess), 0.5 * bias);
    std::printf(
        "genus %d, %d vertices, V (2 pi - double(2 pi)) %.3g: double K - quad K summed %.3g (|.| %.3g); "
        "sum K %.3g (|.| %.3g), area - 4 pi (g - 1) %.3g\n",
        genus, int(mesh.vertex_count()), bias, double(rounding), double(rounding_abs), double(sum), double(sum_abs),
        area_excess);
  }
}

TEST(CirclePackingFlow, RefusesImpossibleTargets) {
  const Input in = torus(10, 6);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult r = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  EXPECT_EQ(r.status, FlowStatus::NoSolution);
  EXPECT_FALSE(r.converged());
}

TEST(CirclePackingFlow, ReportsAnUnconvergedRun) {
  const Input in = genus_surface(2, 1200);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  FlowOptions options;
  options.max_iterations = 2;
  const FlowResult r = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, options);
  EXPECT_EQ(r.status, FlowStatus::MaxIterations);
  EXPECT_FALSE(r.converged());
  EXPECT_GT(r.max_curvature_error, 1e-10);
}

TEST(CirclePackingFit, ReproducesAnEquilateralTorusExactly) {
  // The regular triangular lattice on a torus with unit edges: tangent circles of radius 1/2 fit
  // every edge exactly, and the flat metric is the input itself (zero curvature at the start).
  const Surface s = build_surface(test::grid_torus(9, 7));
  const EdgeData<double> unit(s.mesh, 1.0);
  const CirclePacking packing = fit_circle_packing(s.mesh, unit);
  EXPECT_LT(packing.max_relative_length_error, 1e-8);
  EXPECT_EQ(packing.clamped_edges, 0);
  EXPECT_EQ(packing.reduced_vertices, 0);
  for (Index v = 0; v < s.mesh.vertex_count(); ++v) EXPECT_NEAR(packing.radius[v], 0.5, 1e-8);
  const FlowResult r = circle_packing_flow(s.mesh, packing, Background::Euclidean, {});
  ASSERT_TRUE(r.converged());
  EXPECT_LE(r.iterations, 1);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) EXPECT_NEAR(r.lengths[e] / r.lengths[0], 1.0, 1e-8);
}

TEST(CirclePackingFit, AnglesStayInRangeAndMeetThurstonsVertexCondition) {
  const Input in = genus_surface(3, 3000);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const HalfedgeMesh& m = in.surface.mesh;
  for (double phi : packing.phi) {
    EXPECT_GE(phi, 0.0);
    EXPECT_LE(phi, std::numbers::pi / 2);
  }
  for (Index v = 0; v < m.vertex_count(); ++v) {
    double sum = 0;
    Index h = m.vertex_halfedge(v);
    do {
      sum += packing.phi[HalfedgeMesh::edge(h)];
      h = m.next_outgoing(h);
    } while (h != m.vertex_halfedge(v));
    EXPECT_LT(sum, (m.degree(v) - 2) * std::numbers::pi / 2) << "vertex " << v;
  }
}

TEST(CirclePackingLength, StableFormsMatchTheCosineLaws) {
  const double gi = 0.3, gj = 0.5, phi = 1.1;
  EXPECT_NEAR(circle_packing_length(gi, gj, phi, Background::Euclidean),
              std::sqrt(gi * gi + gj * gj + 2 * gi * gj * std::cos(phi)), 1e-15);
  EXPECT_NEAR(std::cosh(circle_packing_length(gi, gj, phi, Background::Hyperbolic)),
              std::cosh(gi) * std::cosh(gj) + std::sinh(gi) * std::sinh(gj) * std::cos(phi), 1e-14);
  EXPECT_NEAR(radius_from_u(u_from_radius(0.7, Background::Hyperbolic), Background::Hyperbolic), 0.7, 1e-14);
}

TEST(RicciFlow, DirichletVertexScalingRecoversAnInversion) {
  // Inversion in the unit circle, x -> x / |x|^2, is conformal and maps the vertices of a flat
  // square (moved off the origin) to a flat configuration whose straight triangles have lengths
  // l_ij / (|x_i| |x_j|): vertex scaling with u_i = -2 ln |x_i|. With that boundary data fixed,
  // the flat interior solution is unique, so the flow must find u_i = -2 ln |x_i| inside too.
  PolygonSoup soup = test::grid_square(12);
  for (Vec3& p : soup.positions) p += Vec3(0.5, 0.3, 0);
  const Surface square = build_surface(soup);
  const HalfedgeMesh& mesh = square.mesh;
  const EdgeData<double> lengths = edge_lengths_from_positions(mesh, square.positions);
  FlowOptions options;
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.is_boundary_vertex(v)) {
      options.fixed_vertices.push_back(v);
      u0[v] = -2 * std::log(square.positions[v].norm());
    }
  VertexScalingProblem problem(mesh, lengths, Background::Euclidean);
  const FlowResult r = ricci_flow(problem, u0, options);
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_GT(r.iterations, 1);
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(r.u[v], -2 * std::log(square.positions[v].norm()), 1e-11) << v;
    if (!mesh.is_boundary_vertex(v)) EXPECT_LT(std::abs(r.curvature[v]), 1e-11) << v;
  }
}

}  // namespace
}  // namespace erlangen
