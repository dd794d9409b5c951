#include "erlangen/flow/ricci_flow.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/linalg/preconditioned_cg.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace erlangen {

const char* flow_method_name(FlowMethod method) {
  switch (method) {
    case FlowMethod::Newton: return "newton";
    case FlowMethod::Gradient: return "gradient";
  }
  return "unknown";
}

Outcome FlowResult::outcome() const {
  if (converged()) return Outcome::success();
  return Outcome::failure(status == FlowStatus::NoSolution ? Status::NoSolution : Status::NotConverged,
                          "the flow did not converge (" + std::string(flow_status_name(status)) + "): " + reason);
}

const char* flow_status_name(FlowStatus status) {
  switch (status) {
    case FlowStatus::Converged: return "converged";
    case FlowStatus::MaxIterations: return "max_iterations";
    case FlowStatus::TimeLimit: return "time_limit";
    case FlowStatus::LineSearchFailed: return "line_search_failed";
    case FlowStatus::NotPositiveDefinite: return "not_positive_definite";
    case FlowStatus::NoSolution: return "no_solution";
  }
  return "unknown";
}

// Newton's and gradient descent's shared machinery: the free variables (the Euclidean energy is
// invariant under a global scale, so one vertex is pinned there), the lower-triangular Hessian
// whose pattern is built once with a slot per face entry, and the energy path integral.
class FlowSolver {
 public:
  FlowSolver(const ConformalMetricProblem& problem, const std::vector<Index>& fixed_vertices) : problem_(problem) {
    const HalfedgeMesh& m = problem.mesh();
    free_index_.assign(m.vertex_count(), 0);
    for (Index v : fixed_vertices) free_index_[v] = kInvalidIndex;
    Index next = 0;
    const bool pin = problem.scale_invariant() && fixed_vertices.empty();
    for (Index v = 0; v < m.vertex_count(); ++v)
      free_index_[v] = (pin && v == 0) || free_index_[v] == kInvalidIndex ? kInvalidIndex : next++;
    free_count_ = next;
  }

  Index free_count() const { return free_count_; }
  Index free_index(Index v) const { return free_index_[v]; }

  // The problem's triangulation changed: the slots must be looked up again (and the pattern may
  // grow).
  void triangulation_changed() { slots_.clear(); }
  // Whether the pattern grew since the previous call to this (its first build counts).
  bool take_pattern_growth() { return std::exchange(pattern_grew_, false); }

  // Lower triangle of the Hessian over the free variables.
  const Eigen::SparseMatrix<double>& hessian(const Eigen::VectorXd& u) {
    if (slots_.empty()) build_pattern();
    std::fill(lower_.valuePtr(), lower_.valuePtr() + lower_.nonZeros(), 0.0);
    double* values = lower_.valuePtr();
    problem_.for_each_face_block(u, [&](Index f, const std::array<Index, 3>&, const double(&b)[3][3]) {
      const Index* slot = &slots_[6 * f];
      for (int i = 0; i < 3; ++i)
        if (slot[i] >= 0) values[slot[i]] += b[i][i];
      // Off-diagonal pairs (1,2), (2,0), (0,1).
      for (int k = 0; k < 3; ++k)
        if (slot[3 + k] >= 0) values[slot[3 + k]] += b[(k + 1) % 3][(k + 2) % 3];
    });
    return lower_;
  }

  // The largest eigenvalue's Gershgorin bound: max row sum of |H|.
  double gershgorin_bound(const Eigen::VectorXd& u) {
    const Eigen::SparseMatrix<double> full = problem_.hessian(u);
    double bound = 0;
    Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(full.rows());
    for (int k = 0; k < full.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(full, k); it; ++it) row_sums[it.row()] += std::abs(it.value());
    bound = row_sums.maxCoeff();
    return bound;
  }

 private:
  // The pattern is the union of those of every triangulation seen so far: a flip only adds the
  // entries it needs (the ones it removes stay, as explicit zeros), so flips back and forth, or to
  // vertices joined by another edge too, leave the pattern and its symbolic analysis as they were,
  // and after flips only the faces' slots are looked up again, without rebuilding the matrix.
  void build_pattern() {
    const HalfedgeMesh& m = problem_.mesh();
    auto lower_entry = [&](Index a, Index b) {
      const Index i = free_index_[a], j = free_index_[b];
      if (i == kInvalidIndex || j == kInvalidIndex) return std::array<Index, 2>{-1, -1};
      return std::array<Index, 2>{std::max(i, j), std::min(i, j)};
    };
    // The slot of (row, column) in lower_, or -1 when the pattern lacks it.
    auto find_slot = [&](const std::array<Index, 2>& e) -> Index {
      if (lower_.outerSize() != free_count_) return -1;
      const int* begin = lower_.innerIndexPtr() + lower_.outerIndexPtr()[e[1]];
      const int* end = lower_.innerIndexPtr() + lower_.outerIndexPtr()[e[1] + 1];
      const int* found = std::lower_bound(begin, end, e[0]);
      return found != end && *found == e[0] ? Index(found - lower_.innerIndexPtr()) : -1;
    };
    std::vector<std::array<Index, 2>> entries(6 * m.face_count());
    for (Index f = 0; f < m.face_count(); ++f) {
      const Index h0 = m.face_halfedge(f);
      const std::array<Index, 3> v = {m.tail(h0), m.tail(m.next(h0)), m.tail(m.prev(h0))};
      for (int i = 0; i < 3; ++i) entries[6 * f + i] = lower_entry(v[i], v[i]);
      for (int k = 0; k < 3; ++k) entries[6 * f + 3 + k] = lower_entry(v[(k + 1) % 3], v[(k + 2) % 3]);
    }
    slots_.resize(entries.size());
    std::vector<std::array<Index, 2>> missing;
    for (std::size_t s = 0; s < entries.size(); ++s) {
      slots_[s] = entries[s][0] < 0 ? -1 : find_slot(entries[s]);
      if (entries[s][0] >= 0 && slots_[s] < 0) missing.push_back(entries[s]);
    }
    if (missing.empty()) return;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(lower_.nonZeros() + missing.size());
    for (int k = 0; k < lower_.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(lower_, k); it; ++it)
        triplets.emplace_back(it.row(), it.col(), 0.0);
    for (const auto& e : missing) triplets.emplace_back(e[0], e[1], 0.0);
    lower_ = Eigen::SparseMatrix<double>(free_count_, free_count_);
    lower_.setFromTriplets(triplets.begin(), triplets.end());
    lower_.makeCompressed();
    pattern_grew_ = true;
    for (std::size_t s = 0; s < entries.size(); ++s) slots_[s] = entries[s][0] < 0 ? -1 : find_slot(entries[s]);
  }

  const ConformalMetricProblem& problem_;
  std::vector<Index> free_index_;
  Index free_count_ = 0;
  Eigen::SparseMatrix<double> lower_;
  std::vector<Index> slots_;
  bool pattern_grew_ = false;
};

namespace {

double max_abs(const Eigen::VectorXd& k) { return k.size() ? k.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

FlowResult ricci_flow(ConformalMetricProblem& problem, const Eigen::VectorXd& initial_u, const FlowOptions& options) {
  const HalfedgeMesh& mesh = problem.mesh();
  const Background background = problem.background();
  const Stopwatch clock;

  FlowResult result;
  result.background = background;
  result.method = options.method;
  // Gauss-Bonnet with geodesic boundary: the total curvature 2 pi chi equals -kappa * area.
  const double chi = mesh.euler_characteristic();
  for (Index v : options.fixed_vertices)
    if (v < 0 || v >= mesh.vertex_count()) throw std::invalid_argument("ricci_flow: fixed vertex out of range");
  const bool dirichlet = !options.fixed_vertices.empty();
  // (The flow has no spherical metrics at all; a Dirichlet problem has no Gauss-Bonnet condition.)
  const bool gauss_bonnet_fails =
      (background == Background::Hyperbolic && chi >= 0) || (background == Background::Euclidean && chi != 0);
  if ((!dirichlet && gauss_bonnet_fails) || background == Background::Spherical) {
    result.status = FlowStatus::NoSolution;
    result.reason = std::string("no ") + background_name(background) +
                    " metric with zero curvature exists on a surface with Euler characteristic " +
                    std::to_string(int(chi));
    return result;
  }

  FlowSolver solver(problem, options.fixed_vertices);
  // Every evaluation at a u goes through these: a flipping problem first adapts its triangulation,
  // once per u (its Delaunay scan costs as much as a curvature evaluation; at the same u again it
  // would find nothing to flip).
  Eigen::VectorXd adapted_at;
  FlowTimings& timings = result.timings;
  auto adapt = [&](const Eigen::VectorXd& at) {
    if (adapted_at.size() == at.size() && adapted_at == at) return;
    const Stopwatch timer;
    if (problem.adapt_triangulation(at)) solver.triangulation_changed();
    adapted_at = at;
    timings.triangulation += timer.seconds();
  };
  auto valid = [&](const Eigen::VectorXd& at) {
    adapt(at);
    return problem.valid(at);
  };
  // The curvature the flow drives to zero: that of the free vertices.
  auto curvature = [&](const Eigen::VectorXd& at) -> Eigen::VectorXd {
    adapt(at);
    const Stopwatch timer;
    Eigen::VectorXd k = problem.curvature(at);
    for (Index v : options.fixed_vertices) k[v] = 0;
    timings.curvature += timer.seconds();
    return k;
  };
  auto hessian = [&](const Eigen::VectorXd& at) -> const Eigen::SparseMatrix<double>& {
    adapt(at);
    const Stopwatch timer;
    const Eigen::SparseMatrix<double>& H = solver.hessian(at);
    timings.hessian += timer.seconds();
    return H;
  };
  SparseCholesky cholesky(options.fill_ordering);
  int last_cg_iterations = 0;  // of the last solve with a reused factor
  // One symbolic analysis with a fill-reducing ordering; after flips grew the pattern, another
  // one with the same ordering (the fill barely changes, and the ordering is the costly part).
  auto factorize = [&](const Eigen::SparseMatrix<double>& H) {
    const bool grew = solver.take_pattern_growth();
    const Stopwatch analysis;
    if (!cholesky.analyzed()) {
      cholesky.analyze(H);
      ++result.symbolic_analyses;
    } else if (grew) {
      cholesky.reanalyze_keeping_ordering(H);
      ++result.symbolic_analyses;
    }
    timings.symbolic_analysis += analysis.seconds();
    ++result.factorizations;
    last_cg_iterations = 0;
    const Stopwatch numeric;
    const bool ok = cholesky.factorize(H);
    timings.numeric_factorization += numeric.seconds();
    return ok;
  };
  // Inexact Newton: the Newton system at u solved by conjugate gradients preconditioned with the
  // last factorization, of a Hessian at an earlier iterate. Once the iterates move little the
  // preconditioned matrix is close to the identity and a few solves (each far cheaper than a
  // factorization) reach the forcing tolerance. The linear
  // residual is bounded in the 2-norm by `forcing` times max |K|, so the curvature of the linear
  // model drops below forcing * max |K| at every vertex. Returns an empty vector when it did not
  // get there, or when the last solve needed more than half the iterations allowed (the factor is
  // stale: u moved too far since): the caller then factorizes afresh. The polish step tries the
  // factor anyway (`polish`): it starts from the converged u, one step from where the last solve
  // was made, so the factor is no staler than it was for that solve, and a factorization there
  // would be a large share of the whole flow's time.
  auto reused_factor_step = [&](const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& minus_k, double error,
                                double forcing, bool polish) -> Eigen::VectorXd {
    const int allowed = options.reuse_cg_iterations;
    if (allowed <= 0 || !cholesky.factorized() || (!polish && 2 * last_cg_iterations > allowed)) return {};
    const double tolerance = forcing * error / std::max(minus_k.norm(), error);
    const Stopwatch timer;
    const PreconditionedCgResult cg = preconditioned_cg(H, cholesky, minus_k, tolerance, allowed);
    timings.solves += timer.seconds();
    result.cg_iterations += cg.iterations;
    last_cg_iterations = cg.converged ? cg.iterations : allowed;
    if (!cg.converged) return {};
    return cg.x;
  };
  // The Newton direction over the free variables: by reuse when that reaches the forcing
  // tolerance, else from a new factorization. Empty when the Hessian is not positive definite.
  auto newton_step = [&](const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& minus_k, double error,
                         double forcing, bool polish = false) -> Eigen::VectorXd {
    Eigen::VectorXd d = reused_factor_step(H, minus_k, error, forcing, polish);
    if (d.size() > 0) return d;
    if (!factorize(H)) return {};
    const Stopwatch timer;
    Eigen::VectorXd x = cholesky.solve(minus_k);
    timings.solves += timer.seconds();
    return x;
  };
  // (After flips changed the pattern the old factor still preconditions: it is that of a nearby
  // positive definite matrix of the same size; the next factorization re-analyses.)
  const int max_iterations =
      options.max_iterations > 0 ? options.max_iterations : (options.method == FlowMethod::Newton ? 100 : 200000);
  const double threshold = options.tolerance * 2 * std::numbers::pi;

  Eigen::VectorXd u = initial_u;
  if (!valid(u)) {
    result.status = FlowStatus::NoSolution;
    result.reason = "the starting metric is not valid (a triangle violates the triangle inequality)";
    return result;
  }
  Eigen::VectorXd k = curvature(u);
  double energy = 0;
  double step = 0;
  double gradient_step = options.gradient_step;
  if (options.method == FlowMethod::Gradient && gradient_step <= 0) gradient_step = 1.0 / solver.gershgorin_bound(u);
  if (options.method == FlowMethod::Newton) result.linear_solver = cholesky.backend();

  // Restricts a full vector to the free variables and back.
  auto restrict = [&](const Eigen::VectorXd& full) {
    Eigen::VectorXd r(solver.free_count());
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      if (solver.free_index(v) != kInvalidIndex) r[solver.free_index(v)] = full[v];
    return r;
  };
  auto extend = [&](const Eigen::VectorXd& free) {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(mesh.vertex_count());
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      if (solver.free_index(v) != kInvalidIndex) full[v] = free[solver.free_index(v)];
    return full;
  };

  // With a convex energy on all of R^n a Newton step needs no cap; instead its first trial is
  // bounded by a trust radius on max |du|: 1 at first (the cap's step), 4 times the step after a
  // first trial was accepted, twice the accepted step (at least 1) after a cut. Where u must move
  // far it reaches full steps within a few iterations, and no trial runs far beyond where Newton's
  // model holds: each costs a Delaunay flip sequence, and from an unbounded first trial a large
  // conformal factor takes many halvings, each with its flips.
  const bool convex_everywhere = problem.convex_everywhere();
  // An angle sum of 2 pi carries a few ulps per corner: max |K| <= 16 eps 2 pi is rounding.
  constexpr double rounding_level = 16 * std::numeric_limits<double>::epsilon() * 2 * std::numbers::pi;
  // Where the last Newton step's linear solve aims. With a polish to come, at half the rounding
  // level itself: a step from ~1e-9 then lands there directly (its quadratic term is ~1e-16), and
  // the polish is skipped, where aiming 1e-3 below the tolerance lands just above rounding level
  // and pays one more iteration (Hessian, solve, curvature, Delaunay scan) for it.
  const double landing = options.polish_steps > 0 ? 0.5 * rounding_level : 1e-3 * threshold;
  double trust_radius = 1;
  int iteration = 0;
  int polish_left = options.method == FlowMethod::Newton ? options.polish_steps : 0;
  int blocked_steps = 0;  // consecutive Newton steps cut below blocked_step_fraction of the first trial
  for (;; ++iteration) {
    const double error = max_abs(k);
    result.history.push_back({iteration, error, energy, step, clock.seconds()});
    if (options.on_iteration) options.on_iteration(result.history.back());
    if (options.on_state) {
      adapt(u);
      options.on_state(problem, u);
    }
    if (error <= threshold) {
      result.status = FlowStatus::Converged;
      char text[80];
      std::snprintf(text, sizeof text, "max |K| = %.3g <= %.3g", error, threshold);
      result.reason = text;
      // (Nothing to polish when a step already landed at rounding level: an angle sum of 2 pi
      // carries a few ulps per corner, so 16 eps 2 pi = 2.2e-14 is rounding. A step from there
      // solves against rounding noise: it costs a factorization and can add to the layout's edge
      // error without lowering max |K|.)
      if (polish_left-- <= 0 || error <= rounding_level) break;
      // One more full Newton step, kept only if it lowers the error: from an error at the
      // tolerance (~1e-9), a linear solve to 1e-5 of it leaves rounding level; from nearer, a
      // solve to `landing`: below it CG only chases rounding.
      // Plain Newton (no reuse) takes a chord step with the last step's factor instead, as good
      // from there.
      const double polish_forcing = std::max(1e-5, landing / error);
      const Eigen::VectorXd polish =
          options.reuse_cg_iterations <= 0 && cholesky.factorized()
              ? Eigen::VectorXd(cholesky.solve(-restrict(k)))
              : newton_step(hessian(u), -restrict(k), error, polish_forcing, /*polish=*/true);
      if (polish.size() == 0) break;
      const Eigen::VectorXd candidate = u + extend(polish);
      if (!valid(candidate)) break;
      const Eigen::VectorXd k_candidate = curvature(candidate);
      if (max_abs(k_candidate) >= error) break;
      u = candidate;
      k = k_candidate;
      step = 1;
      continue;
    }
    if (iteration >= max_iterations) {
      result.status = FlowStatus::MaxIterations;
      result.reason =
          "stopped after " + std::to_string(max_iterations) + " iterations with max |K| = " + std::to_string(error);
      break;
    }
    if (options.max_seconds > 0 && clock.seconds() > options.max_seconds) {
      result.status = FlowStatus::TimeLimit;
      result.reason =
          "stopped after " + std::to_string(options.max_seconds) + " s with max |K| = " + std::to_string(error);
      break;
    }

    // Search direction over the free variables, extended by zero at a pinned vertex.
    Eigen::VectorXd direction;
    double t = 1.0;
    if (options.method == FlowMethod::Newton) {
      const Eigen::SparseMatrix<double>& H = hessian(u);
      const Eigen::VectorXd minus_k = -restrict(k);
      // Forcing term min(0.1, max |K|): crude solves far from the solution, where the step is
      // cut anyway, and quadratic convergence near it (Eisenstat-Walker's choice 2 in spirit);
      // but never tighter than needed to land at `landing`.
      const double forcing = std::min(0.1, std::max(error, landing / error));
      const Eigen::VectorXd free_direction = newton_step(H, minus_k, error, forcing);
      if (free_direction.size() == 0) {
        result.status = FlowStatus::NotPositiveDefinite;
        result.reason = "Newton step " + std::to_string(iteration) + ": " + cholesky.failure();
        break;
      }
      direction = extend(free_direction);
      // Far from the solution a full step can change a radius by orders of magnitude, beyond
      // where the quadrature of the energy is reliable: cap any |du| at 1 (radius ratio e), unless
      // the energy is convex everywhere (its decrease is then bounded without quadrature, below).
      t = std::min(1.0, (convex_everywhere ? trust_radius : 1.0) / direction.cwiseAbs().maxCoeff());
    } else {
      direction = -extend(restrict(k));
      t = gradient_step;
    }
    const double slope = k.dot(direction);  // directional derivative of the energy, < 0

    // Backtracking: keep u valid, decrease the energy (Armijo), or, once the decrease is below
    // what rounding can resolve, at least halve the curvature error.
    bool accepted = false;
    const double first_t = t;
    Eigen::VectorXd k_next;  // convex_everywhere: K at the next trial's end point, when known
    for (int trial = 0; trial < 60; ++trial, t *= 0.5) {
      const Eigen::VectorXd candidate = u + t * direction;
      if (!valid(candidate)) {
        k_next.resize(0);
        continue;
      }
      if (convex_everywhere) {
        // The energy is convex, so its slope s -> K(u + s d) . d does not decrease along the
        // segment: f(u + t d) - f(u) <= t * end_slope, and <= t/2 (mid_slope + end_slope) with the
        // midpoint. Both bounds are rigorous at any step length, flips or not (a quadrature is
        // exact only to O(t^2) across a flip). The end point alone decides most trials; a
        // midpoint, when needed, is the next trial's end point (0.5 * t is exact).
        const Eigen::VectorXd k_candidate = k_next.size() > 0 ? k_next : curvature(candidate);
        k_next.resize(0);
        const double end_slope = k_candidate.dot(direction);
        double bound = t * end_slope;
        double delta = 0.5 * t * (slope + end_slope);  // the trapezoid's estimate, for the history
        const bool halved = options.method == FlowMethod::Newton && max_abs(k_candidate) <= 0.5 * error;
        bool armijo = bound <= 1e-4 * t * slope;
        if (!armijo && !halved) {
          const Eigen::VectorXd midpoint = u + 0.5 * t * direction;
          if (valid(midpoint)) {
            k_next = curvature(midpoint);
            const double mid_slope = k_next.dot(direction);
            bound = 0.5 * t * (mid_slope + end_slope);
            delta = t / 6 * (slope + 4 * mid_slope + end_slope);
            armijo = bound <= 1e-4 * t * slope;
          }
        }
        const bool tiny = std::abs(t * slope) < 1e-20 * (1 + std::abs(energy));
        if (armijo || (options.method == FlowMethod::Newton && (halved || tiny))) {
          u = candidate;
          k = k_candidate;
          energy += delta;
          step = t;
          accepted = true;
          break;
        }
        if (options.method == FlowMethod::Gradient) gradient_step = 0.5 * t;  // keep the smaller step
        continue;
      }
      // Simpson's rule on the segment: f(u + t d) - f(u) = int_0^t K(u + s d) . d ds, from the
      // slope at u (known), at the midpoint and at the end point (needed anyway): as accurate as
      // two-point Gauss-Legendre (O(t^5)) for one curvature evaluation fewer.
      const Eigen::VectorXd midpoint = u + 0.5 * t * direction;
      if (!valid(midpoint)) continue;
      const double mid_slope = curvature(midpoint).dot(direction);
      const Eigen::VectorXd k_candidate = curvature(candidate);
      const double delta = t / 6 * (slope + 4 * mid_slope + k_candidate.dot(direction));
      const bool armijo = delta <= 1e-4 * t * slope;
      const bool below_rounding =
          std::abs(t * slope) < 1e-20 * (1 + std::abs(energy)) || max_abs(k_candidate) <= 0.5 * error;
      if (armijo || (options.method == FlowMethod::Newton && below_rounding)) {
        u = candidate;
        k = k_candidate;
        energy += delta;
        step = t;
        accepted = true;
        break;
      }
      if (options.method == FlowMethod::Gradient) gradient_step = 0.5 * t;  // keep the smaller step
    }
    if (accepted && options.method == FlowMethod::Newton && convex_everywhere) {
      const double length = step * direction.cwiseAbs().maxCoeff();
      trust_radius = step == first_t ? std::max(trust_radius, 4 * length) : std::max(1.0, 2 * length);
    }
    if (accepted && options.method == FlowMethod::Newton) {
      const bool blocked = step < options.blocked_step_fraction || step < options.blocked_cut_fraction * first_t;
      blocked_steps = blocked ? blocked_steps + 1 : 0;
      if (blocked_steps >= std::max(1, options.blocked_step_limit)) {
        char text[240];
        if (options.blocked_cut_fraction > 0)
          std::snprintf(text, sizeof text,
                        "Newton's steps are blocked (%d steps below %.3g of the full step or cut below %.3g of "
                        "the first trial, max |K| = %f): triangles are about to degenerate on this fixed "
                        "triangulation",
                        std::max(1, options.blocked_step_limit), options.blocked_step_fraction,
                        options.blocked_cut_fraction, max_abs(k));
        else
          std::snprintf(text, sizeof text,
                        "Newton's steps are blocked (%d steps below %.3g of the full step, max |K| = %f): "
                        "triangles are about to degenerate on this fixed triangulation",
                        std::max(1, options.blocked_step_limit), options.blocked_step_fraction, max_abs(k));
        result.status = FlowStatus::LineSearchFailed;
        result.reason = text;
        ++iteration;
        result.history.push_back({iteration, max_abs(k), energy, step, clock.seconds()});
        break;
      }
    }
    if (!accepted) {
      result.status = FlowStatus::LineSearchFailed;
      result.reason = "iteration " + std::to_string(iteration) +
                      ": no step decreased the energy (max |K| = " + std::to_string(error) + ")";
      break;
    }
  }

  // A flow that stalled (iteration limit, blocked line search) with a scale factor collapsed to
  // below e^-30 of the median, on a problem without guaranteed existence, ran to the boundary of
  // its domain: for circle packing Thurston's condition fails for the fitted angles, on a fixed
  // triangulation a triangle degenerates. Only a stalled flow is judged: genuine solutions span
  // e^30 and more (a long protrusion's far end shrinks like e^(-length/radius)), and a flow that
  // still converges towards one is never stopped for its span. Vertex scaling with intrinsic
  // Delaunay flips has a solution for every closed surface and background (Gu, Luo, Sun, Wu 2018;
  // Springborn 2020): it is never judged so.
  if ((result.status == FlowStatus::MaxIterations || result.status == FlowStatus::LineSearchFailed) &&
      !convex_everywhere && u.size() > 0) {
    Eigen::VectorXd sorted = u;
    std::nth_element(sorted.data(), sorted.data() + sorted.size() / 2, sorted.data() + sorted.size());
    Index smallest = 0;
    const double log_ratio = u.minCoeff(&smallest) - sorted[sorted.size() / 2];
    if (log_ratio < -30) {
      char text[600];
      std::snprintf(text, sizeof text,
                    "the scale factor at vertex %lld collapsed to e^%.0f of the median and the flow stalled (%s): %s; "
                    "vertex scaling with intrinsic Delaunay flips (the default scheme) always has a solution",
                    static_cast<long long>(smallest), log_ratio, result.reason.c_str(), problem.collapse_meaning());
      result.status = FlowStatus::NoSolution;
      result.reason = text;
    }
  }

  result.iterations = iteration;
  adapt(u);  // a rejected trial may have left the triangulation of another u
  result.flips = problem.flip_count();
  if (result.flips > 0) result.triangulation = problem.mesh();
  result.u = VertexData<double>(std::vector<double>(u.data(), u.data() + u.size()));
  result.lengths = problem.lengths(u);
  result.radius = VertexData<double>(std::vector<double>(u.size(), 0.0));
  const Eigen::VectorXd all_curvature = dirichlet ? problem.curvature(u) : k;
  result.curvature =
      VertexData<double>(std::vector<double>(all_curvature.data(), all_curvature.data() + all_curvature.size()));
  result.max_curvature_error = max_abs(k);
  result.total_area = problem.total_area(u);
  result.seconds = clock.seconds();
  return result;
}

FlowResult circle_packing_flow(const HalfedgeMesh& mesh, const CirclePacking& packing, Background background,
                               const FlowOptions& options, const Eigen::VectorXd& initial_u) {
  CirclePackingProblem problem(mesh, packing.phi, background);
  const double target_area = -2 * std::numbers::pi * mesh.euler_characteristic();
  const Eigen::VectorXd u = initial_u.size() == mesh.vertex_count()
                                ? initial_u
                                : circle_packing_initial_u(mesh, packing, background, target_area);
  FlowResult result = ricci_flow(problem, u, options);
  if (result.u.size() == mesh.vertex_count())
    for (Index v = 0; v < mesh.vertex_count(); ++v) result.radius[v] = radius_from_u(result.u[v], background);
  return result;
}

FlowResult vertex_scaling_flow(const HalfedgeMesh& mesh, const EdgeData<double>& euclidean_lengths,
                               Background background, const FlowOptions& options, bool delaunay_flips) {
  const double target_area = -2 * std::numbers::pi * mesh.euler_characteristic();
  const EdgeData<double> start = background == Background::Hyperbolic && target_area > 0
                                     ? hyperbolic_lengths_in_conformal_class(mesh, euclidean_lengths, target_area)
                                     : euclidean_lengths;
  VertexScalingProblem problem(mesh, start, background, delaunay_flips);
  FlowResult result = ricci_flow(problem, Eigen::VectorXd::Zero(mesh.vertex_count()), options);
  if (result.triangulation) result.flip_log = problem.flip_log();
  result.input_delaunay_flips = problem.input_delaunay_flips();
  return result;
}

}  // namespace erlangen
