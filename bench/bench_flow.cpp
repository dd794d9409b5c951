// Ricci flow on the built-in genus-2 surface at 10k, 100k and 1M faces: Newton iterations, time
// per iteration, total time, and one CHOLMOD factorization of the same Hessian as the yardstick
// (the target is a total flow time of at most 8 factorizations); and gradient descent against
// Newton to 1e-8 at 10k faces. Peak resident memory of the process is reported as peak_MB.
#include "erlangen/core/stopwatch.hpp"
#include "erlangen/flow/ricci_flow.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <map>

namespace {

using namespace erlangen;

struct Case {
  Surface surface;
  EdgeData<double> lengths;
  CirclePacking packing;
};

const Case& genus_two(long faces) {
  static std::map<long, Case> cache;
  if (auto it = cache.find(faces); it != cache.end()) return it->second;
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 2;
  options.target_faces = faces;
  Case c{build_surface(generate_surface(options)), {}, {}};
  c.lengths = edge_lengths_from_positions(c.surface.mesh, c.surface.positions);
  c.packing = fit_circle_packing(c.surface.mesh, c.lengths);
  return cache[faces] = std::move(c);
}

double peak_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void BM_NewtonFlow(benchmark::State& state) {
  const Case& c = genus_two(state.range(0));
  FlowResult result;
  for (auto _ : state) {
    result = circle_packing_flow(c.surface.mesh, c.packing, Background::Hyperbolic, {});
    if (!result.converged()) state.SkipWithError(result.reason.c_str());
  }
  // The yardstick: one numeric factorization (after the symbolic analysis) of the Hessian at
  // the start.
  const CirclePackingProblem problem(c.surface.mesh, c.packing.phi, Background::Hyperbolic);
  Eigen::VectorXd u(c.surface.mesh.vertex_count());
  for (Index v = 0; v < u.size(); ++v) u[v] = result.u[v];
  const Eigen::SparseMatrix<double> lower =
      Eigen::SparseMatrix<double>(problem.hessian(u).triangularView<Eigen::Lower>());
  SparseCholesky cholesky;
  cholesky.analyze(lower);
  const Stopwatch clock;
  cholesky.factorize(lower);
  const double factorization = clock.seconds();
  state.counters["faces"] = c.surface.mesh.face_count();
  state.counters["newton_steps"] = result.iterations;
  state.counters["s_per_step"] = result.seconds / std::max(1, result.iterations);
  state.counters["factorization_s"] = factorization;
  state.counters["flow_over_factorization"] = result.seconds / factorization;
  state.counters["peak_MB"] = peak_megabytes();
}
BENCHMARK(BM_NewtonFlow)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ToTolerance1e8(benchmark::State& state) {
  const Case& c = genus_two(10000);
  FlowOptions options;
  options.method = state.range(0) ? FlowMethod::Gradient : FlowMethod::Newton;
  options.tolerance = 1e-8;
  FlowResult result;
  for (auto _ : state) result = circle_packing_flow(c.surface.mesh, c.packing, Background::Hyperbolic, options);
  state.SetLabel(flow_method_name(options.method));
  state.counters["steps"] = result.iterations;
  state.counters["converged"] = result.converged();
}
BENCHMARK(BM_ToTolerance1e8)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
