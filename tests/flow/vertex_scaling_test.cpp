#include "erlangen/flow/ricci_flow.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_meshes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

struct Input {
  Surface surface;
  EdgeData<double> lengths;
};

Input make(const PolygonSoup& soup) {
  Input in{build_surface(soup), {}};
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

Input genus_surface(int genus, long faces) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = genus;
  options.target_faces = faces;
  return make(generate_surface(options));
}

// Length cross ratio of interior edge e: (l_jk l_il) / (l_ki l_lj) over the two faces, with
// F(l) = l (Euclidean) or sinh(l/2) (hyperbolic): the invariant of discrete conformal equivalence.
double cross_ratio(const HalfedgeMesh& m, const EdgeData<double>& l, Index e, bool hyperbolic) {
  auto F = [&](Index h) { const double x = l[HalfedgeMesh::edge(h)]; return hyperbolic ? std::sinh(0.5 * x) : x; };
  const Index h = HalfedgeMesh::edge_halfedge(e), t = HalfedgeMesh::twin(h);
  return (F(m.next(h)) * F(m.next(t))) / (F(m.prev(h)) * F(m.prev(t)));
}

TEST(VertexScaling, HessianIsTheJacobianOfTheCurvature) {
  for (Background bg : {Background::Hyperbolic, Background::Euclidean}) {
    const Input in = bg == Background::Hyperbolic ? genus_surface(2, 1200) : make(test::grid_torus(12, 8));
    const HalfedgeMesh& mesh = in.surface.mesh;
    const EdgeData<double> start = bg == Background::Hyperbolic
                                       ? hyperbolic_lengths_in_conformal_class(mesh, in.lengths, 4 * std::numbers::pi)
                                       : in.lengths;
    const VertexScalingProblem problem(mesh, start, bg);
    Eigen::VectorXd u(mesh.vertex_count());
    for (Index v = 0; v < u.size(); ++v) u[v] = 0.05 * std::sin(2.0 * v);
    ASSERT_TRUE(problem.valid(u));
    const Eigen::MatrixXd H(problem.hessian(u));
    double worst = 0;
    for (Index j = 0; j < mesh.vertex_count(); j += std::max<Index>(1, mesh.vertex_count() / 30)) {
      Eigen::VectorXd up = u, down = u;
      up[j] += 1e-6, down[j] -= 1e-6;
      const Eigen::VectorXd column = (problem.curvature(up) - problem.curvature(down)) / 2e-6;
      worst = std::max(worst, (column - H.col(j)).cwiseAbs().maxCoeff() / H.col(j).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-6) << background_name(bg);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
    if (bg == Background::Hyperbolic)
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    else
      EXPECT_GT(eig.eigenvalues()[1], 0.0);  // one zero eigenvalue: the global scale
  }
}

TEST(VertexScaling, HyperbolicMetricIsDiscretelyConformalToTheInput) {
  const Input in = genus_surface(2, 3000);
  const HalfedgeMesh& m = in.surface.mesh;
  const FlowResult r = vertex_scaling_flow(m, in.lengths, Background::Hyperbolic, {});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_NEAR(r.total_area, 4 * std::numbers::pi, 1e-9 * m.vertex_count());
  // Hyperbolic cross ratios of the result equal the Euclidean cross ratios of the input.
  double worst = 0;
  for (Index e = 0; e < m.edge_count(); ++e)
    worst = std::max(worst, std::abs(cross_ratio(m, r.lengths, e, true) / cross_ratio(m, in.lengths, e, false) - 1));
  EXPECT_LT(worst, 1e-10);
}

TEST(VertexScaling, FlatTorusKeepsCrossRatios) {
  const Input in = make(test::grid_torus(20, 10));
  const HalfedgeMesh& m = in.surface.mesh;
  const FlowResult r = vertex_scaling_flow(m, in.lengths, Background::Euclidean, {});
  ASSERT_TRUE(r.converged()) << r.reason;
  double worst = 0;
  for (Index e = 0; e < m.edge_count(); ++e)
    worst = std::max(worst, std::abs(cross_ratio(m, r.lengths, e, false) / cross_ratio(m, in.lengths, e, false) - 1));
  EXPECT_LT(worst, 1e-10);
}

TEST(VertexScaling, AgreesWithCirclePackingOnlyRoughly) {
  // Both are discretizations of the same smooth uniformization: on a fine near-equilateral mesh
  // their hyperbolic areas agree exactly (Gauss-Bonnet) and their edge lengths to the fit error.
  const Input in = genus_surface(2, 3000);
  const FlowResult vs = vertex_scaling_flow(in.surface.mesh, in.lengths, Background::Hyperbolic, {});
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult cp = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  ASSERT_TRUE(vs.converged() && cp.converged());
  EXPECT_NEAR(vs.total_area, cp.total_area, 1e-8 * in.surface.mesh.vertex_count());
  double total_vs = 0, total_cp = 0;
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e) total_vs += vs.lengths[e], total_cp += cp.lengths[e];
  EXPECT_NEAR(total_vs / total_cp, 1.0, 0.2);
}

}  // namespace
}  // namespace erlangen
