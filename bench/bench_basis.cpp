// The canonical basis (canonical_basis(), verification included) on the double of pizza.obj
// (genus 146, 100k faces; skipped when ../shared is absent) and on the built-in genus-2 surface
// at 1M faces. Reported: genus, refined faces, cut-and-paste steps, total loop length and the
// peak resident memory of the process (peak_MB). Too slow for a unit test at genus 146 (tens of
// seconds), so measured here; the smaller doubles are CanonicalBasis/DoublesOfLargeSharedMeshes.
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/topology/canonical_basis.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

namespace {

using namespace erlangen;

struct Case {
  HalfedgeMesh mesh;
  EdgeData<double> lengths;
};

Case closed_case(const Surface& surface) {
  if (surface.mesh.boundary_loop_count() == 0)
    return {surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions)};
  DoubleCover dc = double_cover(surface.mesh);
  std::vector<Vec3> positions;
  for (Index v : dc.original_vertex) positions.push_back(surface.positions[v]);
  EdgeData<double> lengths = edge_lengths_from_positions(dc.mesh, positions);
  return {std::move(dc.mesh), std::move(lengths)};
}

double peak_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void run(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    const CanonicalBasis basis = canonical_basis(c.mesh, c.lengths);
    if (basis.status != CanonicalBasisStatus::Ok) {
      state.SkipWithError(basis.reason.c_str());
      return;
    }
    double total = 0;
    for (const SurfaceLoop& loop : basis.loops) total += loop.length;
    state.counters["genus"] = basis.genus;
    state.counters["refined_faces"] = double(basis.refined.mesh.face_count());
    state.counters["pastes"] = basis.cut_and_paste_steps;
    state.counters["loop_length"] = total;
  }
  state.counters["peak_MB"] = peak_megabytes();
}

void BM_CanonicalBasisPizzaDouble(benchmark::State& state) {
  const std::filesystem::path file = ERLANGEN_BENCH_SHARED_MESHES "/pizza.obj";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("../shared/data/meshes/pizza.obj is absent");
    return;
  }
  run(state, closed_case(build_surface(read_mesh(file.string()))));
}
BENCHMARK(BM_CanonicalBasisPizzaDouble)->Unit(benchmark::kSecond)->Iterations(1);

void BM_CanonicalBasisGenusTwo1M(benchmark::State& state) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 2;
  options.target_faces = 1000000;
  run(state, closed_case(build_surface(generate_surface(options))));
}
BENCHMARK(BM_CanonicalBasisGenusTwo1M)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
