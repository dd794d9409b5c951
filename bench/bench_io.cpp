// Reading speed of one mesh file (the read only: bytes to PolygonSoup). The file is named by
// ERLANGEN_BENCH_MESH, else the 900k-face feline beside the checkout.
#include "erlangen/io/read_mesh.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

namespace {

std::string bench_mesh() {
  if (const char* path = std::getenv("ERLANGEN_BENCH_MESH"); path && *path) return path;
  return ERLANGEN_BENCH_DEFAULT_MESH;
}

void BM_ReadMesh(benchmark::State& state) {
  const std::string path = bench_mesh();
  std::size_t triangles = 0;
  try {
    triangles = erlangen::read_mesh(path).triangles.size();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) {
    erlangen::PolygonSoup soup = erlangen::read_mesh(path);
    benchmark::DoNotOptimize(soup.triangles.data());
  }
  state.SetLabel(path);
  state.counters["triangles"] = double(triangles);
  state.counters["triangles/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReadMesh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
