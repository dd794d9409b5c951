#include "erlangen/flow/conformal_accuracy.hpp"
#include "erlangen/flow/intrinsic_delaunay.hpp"
#include "erlangen/flow/ricci_flow.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_meshes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

PolygonSoup genus_soup(int genus, long faces) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = genus;
  options.target_faces = faces;
  return generate_surface(options);
}

Input genus_surface(int genus, long faces) { return make(genus_soup(genus, faces)); }

// Length cross ratio of interior edge e: (l_jk l_il) / (l_ki l_lj) over the two faces, with
// F(l) = l (Euclidean) or sinh(l/2) (hyperbolic): the invariant of discrete conformal equivalence.
double cross_ratio(const HalfedgeMesh& m, const EdgeData<double>& l, Index e, bool hyperbolic) {
  auto F = [&](Index h) {
    const double x = l[HalfedgeMesh::edge(h)];
    return hyperbolic ? std::sinh(0.5 * x) : x;
  };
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
    if (bg == Background::Hyperbolic) EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    else EXPECT_GT(eig.eigenvalues()[1], 0.0);  // one zero eigenvalue: the global scale
  }
}

TEST(VertexScaling, HyperbolicStartHasTheGaussBonnetArea) {
  // The flow's start (ricci_flow.cpp) is the input's conformal class at hyperbolic area 4 pi for
  // genus 2: then u has no global shift to make. It was scaled to *Euclidean* area 4 pi once,
  // which (sinh(l_h / 2) = s l, so l_h ~ 2 s l) is ~16 pi hyperbolic, and cost Newton a step.
  for (long faces : {1200L, 5000L}) {
    const Input in = genus_surface(2, faces);
    const HalfedgeMesh& m = in.surface.mesh;
    const EdgeData<double> start = hyperbolic_lengths_in_conformal_class(m, in.lengths, 4 * std::numbers::pi);
    double area = 0;
    for (Index f = 0; f < m.face_count(); ++f) {
      const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
      area += triangle_area_from_lengths(start[HalfedgeMesh::edge(h0)], start[HalfedgeMesh::edge(h1)],
                                         start[HalfedgeMesh::edge(h2)], Background::Hyperbolic);
    }
    // Off by the relative O(face area) of hyperbolic trigonometry: 4 pi / F ~ 1e-2 at 1200 faces.
    EXPECT_NEAR(area / (4 * std::numbers::pi), 1.0, 4 * std::numbers::pi / m.face_count()) << faces << " faces";
    std::printf("genus 2 at %ld faces: start's hyperbolic area / 4 pi = %.6f\n", faces, area / (4 * std::numbers::pi));
  }
}

TEST(VertexScaling, HyperbolicMetricIsDiscretelyConformalToTheInput) {
  const Input in = genus_surface(2, 3000);
  const HalfedgeMesh& m = in.surface.mesh;
  const FlowResult r = vertex_scaling_flow(m, in.lengths, Background::Hyperbolic, {}, /*delaunay_flips=*/false);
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
  const FlowResult r = vertex_scaling_flow(m, in.lengths, Background::Euclidean, {}, /*delaunay_flips=*/false);
  ASSERT_TRUE(r.converged()) << r.reason;
  double worst = 0;
  for (Index e = 0; e < m.edge_count(); ++e)
    worst = std::max(worst, std::abs(cross_ratio(m, r.lengths, e, false) / cross_ratio(m, in.lengths, e, false) - 1));
  EXPECT_LT(worst, 1e-10);
  // conformal_accuracy measures the same (as a log), on every interior edge.
  const ConformalAccuracy accuracy = conformal_accuracy(m, in.lengths, m, r.lengths, Background::Euclidean);
  EXPECT_EQ(accuracy.compared_edges, m.edge_count());
  EXPECT_NEAR(accuracy.max_log_cross_ratio_error, std::log1p(worst), 1e-3 * worst + 1e-15);
}

TEST(VertexScaling, AgreesWithCirclePackingOnlyRoughly) {
  // Both are discretizations of the same smooth uniformization: on a fine near-equilateral mesh
  // their hyperbolic areas agree exactly (Gauss-Bonnet) and their edge lengths to the fit error.
  const Input in = genus_surface(2, 3000);
  const FlowResult vs = vertex_scaling_flow(in.surface.mesh, in.lengths, Background::Hyperbolic, {}, false);
  const CirclePacking packing = fit_circle_packing(in.surface.mesh, in.lengths);
  const FlowResult cp = circle_packing_flow(in.surface.mesh, packing, Background::Hyperbolic, {});
  ASSERT_TRUE(vs.converged() && cp.converged());
  EXPECT_NEAR(vs.total_area, cp.total_area, 1e-8 * in.surface.mesh.vertex_count());
  double total_vs = 0, total_cp = 0;
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e) total_vs += vs.lengths[e], total_cp += cp.lengths[e];
  EXPECT_NEAR(total_vs / total_cp, 1.0, 0.2);
}

// Another triangulation of the same piecewise flat surface: every `stride`-th edge whose
// quadrilateral is convex (where both new triangles are valid) flipped to its geodesic diagonal.
struct FlippedStart {
  HalfedgeMesh mesh;
  EdgeData<double> lambda;
  Index flips = 0;
};
FlippedStart retriangulate(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, Index stride) {
  FlippedStart s{mesh, lambda};
  auto l = [&](Index h) { return std::exp(0.5 * s.lambda[HalfedgeMesh::edge(h)]); };
  auto corner = [&](Index h) {  // the angle at tail(h) of face(h)
    return corner_angle_from_lengths(l(s.mesh.next(h)), l(h), l(s.mesh.prev(h)));
  };
  for (Index e = 0; e < s.mesh.edge_count(); e += stride) {
    const Index h = 2 * e, t = 2 * e + 1;
    if (corner(h) + corner(s.mesh.next(t)) > std::numbers::pi - 0.05 ||
        corner(t) + corner(s.mesh.next(h)) > std::numbers::pi - 0.05)
      continue;
    const double flipped = geodesic_flipped_log_length(s.mesh, s.lambda, e);
    if (!s.mesh.flip_edge(e)) continue;
    s.lambda[e] = flipped;
    ++s.flips;
  }
  return s;
}

EdgeData<double> lengths_from_log(const EdgeData<double>& lambda, Background bg) {
  EdgeData<double> l = lambda;
  for (double& x : l.values) x = bg == Background::Hyperbolic ? 2 * std::asinh(std::exp(0.5 * x)) : std::exp(0.5 * x);
  return l;
}

TEST(VertexScalingFlips, EveryTriangulationOfTheSurfaceReachesTheSameMetric) {
  // The flow runs in the class of the surface's intrinsic Delaunay triangulation (Gillespie,
  // Springborn and Crane 2021), not of the triangulation it is given: two triangulations of one
  // piecewise flat surface end at the same u (Euclidean: up to the pinned vertex 0, the same in
  // both) and the same area. Ptolemy flips from the given triangulation at u = 0 stay in that
  // triangulation's class instead, a different metric, which the test measures as well.
  for (Background bg : {Background::Euclidean, Background::Hyperbolic}) {
    SCOPED_TRACE(background_name(bg));
    const Input in = bg == Background::Hyperbolic ? genus_surface(2, 1200)
                                                  : make(test::with_slivers(test::grid_torus(14, 8), 5, 0.05));
    const HalfedgeMesh& mesh = in.surface.mesh;
    EdgeData<double> lambda(mesh);
    const EdgeData<double> start = bg == Background::Hyperbolic
                                       ? hyperbolic_lengths_in_conformal_class(mesh, in.lengths, 4 * std::numbers::pi)
                                       : in.lengths;
    for (Index e = 0; e < mesh.edge_count(); ++e)
      lambda[e] = 2 * std::log(bg == Background::Hyperbolic ? std::sinh(0.5 * start[e]) : start[e]);
    const FlippedStart other = retriangulate(mesh, lambda, 3);
    EXPECT_GT(other.flips, mesh.edge_count() / 20);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mesh.vertex_count());
    ASSERT_FALSE(is_delaunay(other.mesh, other.lambda, zero));
    VertexScalingProblem a(mesh, lengths_from_log(lambda, bg), bg, true);
    VertexScalingProblem b(other.mesh, lengths_from_log(other.lambda, bg), bg, true);
    EXPECT_GT(b.input_delaunay_flips(), 0);
    const FlowResult ra = ricci_flow(a, zero, {}), rb = ricci_flow(b, zero, {});
    ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << " / " << rb.reason;
    double worst = 0;
    for (Index v = 0; v < mesh.vertex_count(); ++v) worst = std::max(worst, std::abs(ra.u[v] - rb.u[v]));
    EXPECT_LT(worst, 1e-9);
    EXPECT_NEAR(ra.total_area, rb.total_area, 1e-10 * ra.total_area);

    // The other triangulation's own class: made Delaunay by Ptolemy at u = 0, where the flow has
    // no geodesic flips left to make.
    HalfedgeMesh own = other.mesh;
    EdgeData<double> own_lambda = other.lambda;
    make_delaunay(own, own_lambda, zero);
    VertexScalingProblem c(own, lengths_from_log(own_lambda, bg), bg, true);
    EXPECT_EQ(c.input_delaunay_flips(), 0);
    const FlowResult rc = ricci_flow(c, zero, {});
    ASSERT_TRUE(rc.converged()) << rc.reason;
    double apart = 0;
    for (Index v = 0; v < mesh.vertex_count(); ++v) apart = std::max(apart, std::abs(ra.u[v] - rc.u[v]));
    EXPECT_GT(apart, 1e3 * worst + 1e-6);
    std::printf(
        "%s: %lld geodesic flips, flow flips %lld / %lld, max |du| %.3g (the triangulation's own class: %.3g)\n",
        background_name(bg), (long long)other.flips, (long long)ra.flips, (long long)rb.flips, worst, apart);
  }
}

TEST(VertexScalingFlips, PtolemyFlipsKeepTheClass) {
  // Flip, flow, compare: the surface's class in Penner coordinates on its own triangulation
  // (lambda*), with every third edge then flipped by Ptolemy (non-Delaunay quadrilaterals
  // included) and made Delaunay again by Ptolemy, is the same decorated ideal surface: the flow
  // from it (which finds nothing to flip geodesically) ends at the same u.
  const Input in = make(test::with_slivers(test::grid_torus(14, 8), 5, 0.05));
  const HalfedgeMesh& mesh = in.surface.mesh;
  EdgeData<double> lambda(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) lambda[e] = 2 * std::log(in.lengths[e]);
  const DelaunayClass surface_class = delaunay_class_log_lengths(mesh, lambda);
  HalfedgeMesh flipped = mesh;
  EdgeData<double> flipped_lambda = surface_class.log_lengths;
  Index flips = 0;
  for (Index e = 0; e < mesh.edge_count(); e += 3) {
    const double l = ptolemy_flipped_log_length(flipped, flipped_lambda, e);
    if (flipped.flip_edge(e)) flipped_lambda[e] = l, ++flips;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mesh.vertex_count());
  EXPECT_GT(make_delaunay(flipped, flipped_lambda, zero).flips, 0);
  VertexScalingProblem a(mesh, in.lengths, Background::Euclidean, true);
  VertexScalingProblem b(flipped, lengths_from_log(flipped_lambda, Background::Euclidean), Background::Euclidean, true);
  EXPECT_EQ(b.input_delaunay_flips(), 0);
  const FlowResult ra = ricci_flow(a, zero, {}), rb = ricci_flow(b, zero, {});
  ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << " / " << rb.reason;
  double worst = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) worst = std::max(worst, std::abs(ra.u[v] - rb.u[v]));
  EXPECT_LT(worst, 1e-9);
  std::printf("%lld Ptolemy flips, max |du| %.3g\n", (long long)flips, worst);
}

TEST(VertexScalingFlips, DelaunayAfterEveryStepAndFailsWithoutFlips) {
  // The adversarial meshes: slivers at degree-3 vertices, on a torus (flat target) and a genus-2
  // surface (hyperbolic target). The fixed triangulation cannot reach zero curvature; with flips
  // the flow converges, Delaunay after every step, and stays exactly in the input's conformal
  // class on the edges the flips left alone.
  for (Background bg : {Background::Euclidean, Background::Hyperbolic}) {
    SCOPED_TRACE(background_name(bg));
    const Input in = bg == Background::Hyperbolic ? make(test::with_slivers(genus_soup(2, 600), 3, 0.02))
                                                  : make(test::with_slivers(test::grid_torus(14, 8), 3, 0.02));
    const HalfedgeMesh& mesh = in.surface.mesh;
    FlowOptions fixed_options;
    fixed_options.max_iterations = 25;  // it stalls within 25 steps; 100 only cost test time
    const FlowResult fixed = vertex_scaling_flow(mesh, in.lengths, bg, fixed_options, false);
    std::printf("%s fixed: %s (%s), %d iterations\n", background_name(bg), flow_status_name(fixed.status),
                fixed.reason.c_str(), fixed.iterations);
    EXPECT_FALSE(fixed.converged());

    // Both linear-solver policies: a factorization at every step (then every pattern change
    // is re-analysed before the next one) and the default reuse of factorizations by
    // preconditioned conjugate gradients (an old factor of another pattern still preconditions).
    for (int reuse : {0, FlowOptions{}.reuse_cg_iterations}) {
      SCOPED_TRACE(reuse ? "reusing factorizations" : "factorizing every step");
      FlowOptions options;
      options.reuse_cg_iterations = reuse;
      int checked = 0, delaunay = 0;
      options.on_state = [&](const ConformalMetricProblem& p, const Eigen::VectorXd& u) {
        const auto& vs = dynamic_cast<const VertexScalingProblem&>(p);
        ++checked;
        delaunay += is_delaunay(vs.mesh(), vs.log_lengths(), u);
      };
      const FlowResult r = vertex_scaling_flow(mesh, in.lengths, bg, options);
      ASSERT_TRUE(r.converged()) << r.reason;
      EXPECT_EQ(delaunay, checked);
      EXPECT_GT(checked, 2);
      EXPECT_GT(r.flips, 0);
      ASSERT_TRUE(r.triangulation.has_value());
      if (reuse == 0) EXPECT_GE(r.symbolic_analyses, 2);
      EXPECT_LE(r.symbolic_analyses, r.factorizations);
      if (bg == Background::Hyperbolic) EXPECT_NEAR(r.total_area, 4 * std::numbers::pi, 1e-9 * mesh.vertex_count());
      // Against the surface's class (its intrinsic Delaunay triangulation's, on the input's edges).
      const ConformalAccuracy accuracy =
          conformal_accuracy(mesh, delaunay_class_lengths(mesh, in.lengths), *r.triangulation, r.lengths, bg);
      EXPECT_GT(accuracy.compared_edges, 0);
      EXPECT_LT(accuracy.max_log_cross_ratio_error, 1e-10);
      std::printf(
          "%s flips (reuse %d): %d iterations, %lld flips, %d analyses, %d factorizations, %lld/%lld edges compared, "
          "max error %.3g\n",
          background_name(bg), reuse, r.iterations, (long long)r.flips, r.symbolic_analyses, r.factorizations,
          (long long)accuracy.compared_edges, (long long)accuracy.interior_edges, accuracy.max_log_cross_ratio_error);
    }
  }
}

TEST(VertexScalingFlips, FarConformalFactorTakesFullNewtonSteps) {
  // A conformal bump w of height 12 as the start (the metric lambda + w_i + w_j, in the input's
  // class): the flow must come back to the plain solution. (Bumping lambda itself instead would
  // give another piecewise flat surface, whose intrinsic Delaunay class is another class.) A cap
  // |du| <= 1 needs at least 12
  // steps; with flips the energy is convex everywhere, the line search bounds it by the slope's
  // monotonicity and the trust radius grows (ricci_flow.cpp). Flat: 9 steps. Hyperbolic: the
  // bump's long edges make near-ideal triangles whose curvature barely responds to u, so Newton's
  // first direction is ~3e4 long and the steps stay cut for a while (13 observed): the bound is
  // asserted for the flat target only.
  for (Background bg : {Background::Euclidean, Background::Hyperbolic}) {
    SCOPED_TRACE(background_name(bg));
    const Input in = bg == Background::Hyperbolic ? genus_surface(2, 1200) : make(test::grid_torus(24, 12));
    const HalfedgeMesh& mesh = in.surface.mesh;
    const EdgeData<double> start = bg == Background::Hyperbolic
                                       ? hyperbolic_lengths_in_conformal_class(mesh, in.lengths, 4 * std::numbers::pi)
                                       : in.lengths;
    const Vec3 centre = in.surface.positions[0];
    Eigen::VectorXd w(mesh.vertex_count());
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      w[v] = 12 * std::exp(-(in.surface.positions[std::size_t(v)] - centre).squaredNorm() / 0.5);
    VertexScalingProblem plain(mesh, start, bg, true), far(mesh, start, bg, true);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mesh.vertex_count());
    const FlowResult ra = ricci_flow(plain, zero, {}), rb = ricci_flow(far, w, {});
    ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << " / " << rb.reason;
    // Euclidean: the flow keeps u_0 at its start, so the far solution is the plain one shifted by w_0.
    const double shift = bg == Background::Euclidean ? w[0] : 0.0;
    double worst = 0;
    for (Index v = 0; v < mesh.vertex_count(); ++v) worst = std::max(worst, std::abs(rb.u[v] - shift - ra.u[v]));
    EXPECT_LT(worst, 1e-9);
    if (bg == Background::Euclidean) EXPECT_LT(rb.iterations, 12);
    EXPECT_LT(rb.iterations, 20);
    EXPECT_GT(rb.flips, 0);
    std::printf("%s: bump 12, %d iterations (plain %d), %lld flips, max |u_far - u_plain| %.3g, first step %.3g\n",
                background_name(bg), rb.iterations, ra.iterations, (long long)rb.flips, worst, rb.history[1].step);
  }
}

TEST(VertexScalingFlips, BuiltinGenusTwoTakesNoMoreNewtonStepsThanCirclePacking) {
  // From u = 0 at the Gauss-Bonnet area the Newton steps are full from the start (max |du| 0.6),
  // and the last one's solve aims at rounding level, so no polish step follows (ricci_flow.cpp):
  // 5 steps, as circle packing from its fitted radii. (Before: 7, the start at 4x the area, u
  // falling by ln 2 more than it needs to, and a polish from 3e-14.)
  const Input in = genus_surface(2, 5000);
  const HalfedgeMesh& mesh = in.surface.mesh;
  const FlowResult vs = vertex_scaling_flow(mesh, in.lengths, Background::Hyperbolic, {});
  const FlowResult cp = circle_packing_flow(mesh, fit_circle_packing(mesh, in.lengths), Background::Hyperbolic, {});
  ASSERT_TRUE(vs.converged() && cp.converged()) << vs.reason << " / " << cp.reason;
  EXPECT_LE(vs.iterations, 5);
  EXPECT_LE(vs.iterations, cp.iterations);
  EXPECT_LT(vs.max_curvature_error, 2.2e-14);
  for (std::size_t i = 1; i < vs.history.size(); ++i) EXPECT_EQ(vs.history[i].step, 1.0) << "step " << i;
  std::printf(
      "genus 2, %lld faces: vertex scaling %d steps (%d factorizations, %d CG, %lld flips, max |K| %.3g), "
      "circle packing %d\n",
      (long long)mesh.face_count(), vs.iterations, vs.factorizations, vs.cg_iterations, (long long)vs.flips,
      vs.max_curvature_error, cp.iterations);
}

TEST(VertexScalingFlips, ReusedFactorsOnTheUnionPatternMatchPlainNewton) {
  // A conformal bump of height 4 makes the flow flip edges at many steps (not only at u = 0), so
  // the Hessian's pattern grows (ricci_flow.cpp keeps the union of the patterns, re-analysed with
  // the first ordering) while the conjugate-gradient steps and the polish reuse factors of earlier
  // patterns. Plain Newton (a factorization at every step) must reach the same u.
  const Input in = genus_surface(2, 1200);
  const HalfedgeMesh& mesh = in.surface.mesh;
  const EdgeData<double> start = hyperbolic_lengths_in_conformal_class(mesh, in.lengths, 4 * std::numbers::pi);
  const Vec3 centre = in.surface.positions[0];
  EdgeData<double> bumped(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    auto w = [&](Index v) {
      return 4 * std::exp(-(in.surface.positions[std::size_t(v)] - centre).squaredNorm() / 0.5);
    };
    bumped[e] = 2 * std::log(std::sinh(0.5 * start[e])) + w(mesh.tail(h)) + w(mesh.head(h));
  }
  const EdgeData<double> lengths = lengths_from_log(bumped, Background::Hyperbolic);
  VertexScalingProblem reusing(mesh, lengths, Background::Hyperbolic, true),
      plain(mesh, lengths, Background::Hyperbolic, true);
  FlowOptions plain_newton;
  plain_newton.reuse_cg_iterations = 0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mesh.vertex_count());
  const FlowResult ra = ricci_flow(reusing, zero, {}), rb = ricci_flow(plain, zero, plain_newton);
  ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << " / " << rb.reason;
  EXPECT_GT(ra.symbolic_analyses, 1);  // the flips during the flow grew the pattern
  EXPECT_GT(ra.cg_iterations, 0);
  double worst = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) worst = std::max(worst, std::abs(ra.u[v] - rb.u[v]));
  EXPECT_LT(worst, 1e-10);
  // Both polished to rounding level: the CG polish on an older factor as well as the chord step.
  EXPECT_LT(ra.max_curvature_error, 1e-13);
  EXPECT_LT(rb.max_curvature_error, 1e-13);
  std::printf(
      "reusing: %d iterations, %lld flips, %d analyses, %d factorizations, %d cg, max |K| %.3g; plain: %d, %d, %d, "
      "%.3g; "
      "max |du| %.3g\n",
      ra.iterations, (long long)ra.flips, ra.symbolic_analyses, ra.factorizations, ra.cg_iterations,
      ra.max_curvature_error, rb.iterations, rb.symbolic_analyses, rb.factorizations, rb.max_curvature_error, worst);
}

}  // namespace
}  // namespace erlangen
