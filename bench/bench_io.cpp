// Reading and validating a large mesh: bytes -> PolygonSoup (read) and PolygonSoup -> validated
// HalfedgeMesh (build_surface), for OBJ and binary PLY. The mesh is the built-in genus-2 surface
// at ERLANGEN_BENCH_FACES faces (default 1,000,000), written once to a temporary folder; set
// ERLANGEN_BENCH_MESH to measure a file of your own instead. BM_ReadEdgeLengths reads the
// mesh's own edge lengths back from a `--lengths` file (one line per edge).
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

namespace {

// Path of the benchmark mesh in the given format, written on first use.
const std::string& bench_mesh(const std::string& extension) {
  static std::map<std::string, std::string> paths;
  if (auto it = paths.find(extension); it != paths.end()) return it->second;
  if (const char* path = std::getenv("ERLANGEN_BENCH_MESH"); path && *path) return paths[extension] = path;
  static const erlangen::PolygonSoup soup = [] {
    erlangen::SurfaceOptions options;
    options.kind = erlangen::SurfaceKind::Genus;
    options.genus = 2;
    const char* faces = std::getenv("ERLANGEN_BENCH_FACES");
    options.target_faces = faces ? std::atol(faces) : 1000000;
    return erlangen::generate_surface(options);
  }();
  const auto path = std::filesystem::temp_directory_path() / ("erlangen_bench_io" + extension);
  erlangen::write_mesh(path.string(), soup.positions, soup.triangles);
  return paths[extension] = path.string();
}

void report(benchmark::State& state, const std::string& path, std::size_t triangles) {
  state.SetLabel(path);
  state.counters["faces"] = double(triangles);
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}

void BM_Read(benchmark::State& state, const std::string& extension) {
  const std::string& path = bench_mesh(extension);
  std::size_t triangles = 0;
  for (auto _ : state) {
    erlangen::PolygonSoup soup = erlangen::read_mesh(path);
    triangles = soup.triangles.size();
    benchmark::DoNotOptimize(soup.triangles.data());
  }
  report(state, path, triangles);
}

void BM_Validate(benchmark::State& state, const std::string& extension) {
  const std::string& path = bench_mesh(extension);
  const erlangen::PolygonSoup soup = erlangen::read_mesh(path);
  for (auto _ : state) {
    erlangen::Surface surface = erlangen::build_surface(soup);
    benchmark::DoNotOptimize(surface.mesh.halfedge_count());
  }
  report(state, path, soup.triangles.size());
}

void BM_ReadAndValidate(benchmark::State& state, const std::string& extension) {
  const std::string& path = bench_mesh(extension);
  std::size_t triangles = 0;
  for (auto _ : state) {
    erlangen::Surface surface = erlangen::build_surface(erlangen::read_mesh(path));
    triangles = surface.mesh.face_count();
    benchmark::DoNotOptimize(surface.mesh.halfedge_count());
  }
  report(state, path, triangles);
}

void BM_ReadEdgeLengths(benchmark::State& state) {
  const std::string& mesh_path = bench_mesh(".ply");
  const erlangen::Surface surface = erlangen::build_surface(erlangen::read_mesh(mesh_path));
  const auto path = std::filesystem::temp_directory_path() / "erlangen_bench_io_lengths.txt";
  erlangen::write_edge_lengths(path.string(), surface,
                               erlangen::edge_lengths_from_positions(surface.mesh, surface.positions));
  for (auto _ : state) {
    erlangen::EdgeData<double> lengths = erlangen::read_edge_lengths(path.string(), surface);
    benchmark::DoNotOptimize(lengths[0]);
  }
  report(state, path.string(), std::size_t(surface.mesh.face_count()));
  state.counters["edges"] = double(surface.mesh.edge_count());
}

BENCHMARK_CAPTURE(BM_Read, obj, std::string(".obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read, ply, std::string(".ply"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Validate, ply, std::string(".ply"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadAndValidate, obj, std::string(".obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadAndValidate, ply, std::string(".ply"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadEdgeLengths)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
