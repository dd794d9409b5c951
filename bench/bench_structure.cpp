// The whole `structure` job against its floor (issue 21): for one input, the time of one CHOLMOD
// numeric factorization of a matrix with the pattern of the flow's Hessian (the closed mesh's
// vertex adjacency), and every stage of surface_structure() and of writing its files, each as a
// multiple of that factorization. Prints one markdown row; bench/structure_table.sh runs one
// process per input so that the peak memory is the input's own.
//
//   bench_structure MESH_FILE | builtin:KIND:FACES[:GENUS]   (KIND: sphere, torus, genus)
//
// The factorization is the median of three, after one symbolic analysis with the flow's
// ordering (FillOrdering::Best); its values are those of the graph Laplacian plus the identity,
// positive definite on any mesh (the supernodal factorization's cost depends on the pattern only).
#include "erlangen/core/stopwatch.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/render/structure_outputs.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <Eigen/SparseCore>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace erlangen;

double factorization_seconds(const HalfedgeMesh& mesh) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(std::size_t(mesh.vertex_count() + mesh.edge_count()));
  std::vector<double> degree(std::size_t(mesh.vertex_count()), 1.0);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index g = HalfedgeMesh::edge_halfedge(e);
    const Index a = std::max(mesh.tail(g), mesh.head(g)), b = std::min(mesh.tail(g), mesh.head(g));
    entries.emplace_back(a, b, -1.0);
    degree[std::size_t(a)] += 1, degree[std::size_t(b)] += 1;
  }
  for (Index v = 0; v < mesh.vertex_count(); ++v) entries.emplace_back(v, v, degree[std::size_t(v)]);
  Eigen::SparseMatrix<double> lower(mesh.vertex_count(), mesh.vertex_count());
  lower.setFromTriplets(entries.begin(), entries.end());
  SparseCholesky cholesky(FillOrdering::Best);
  cholesky.analyze(lower);
  std::vector<double> times;
  for (int k = 0; k < 3; ++k) {
    const Stopwatch clock;
    if (!cholesky.factorize(lower)) return -1;
    times.push_back(clock.seconds());
  }
  std::sort(times.begin(), times.end());
  return times[1];
}

PolygonSoup load(const std::string& spec, std::string& name) {
  if (spec.rfind("builtin:", 0) != 0) {
    name = std::filesystem::path(spec).filename().string();
    return read_mesh(spec);
  }
  // builtin:KIND:FACES[:GENUS]
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = spec.find(':', start)) != std::string::npos; start = colon + 1)
    parts.push_back(spec.substr(start, colon - start));
  parts.push_back(spec.substr(start));
  SurfaceOptions options;
  options.kind = surface_kind_from_name(parts.at(1));
  options.target_faces = std::stol(parts.at(2));
  if (parts.size() > 3) options.genus = std::stoi(parts[3]);
  name = "built-in ";
  name += parts[1];
  if (options.kind == SurfaceKind::Genus) name.append(1, ' ').append(std::to_string(options.genus));
  return generate_surface(options);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_structure MESH_FILE | builtin:KIND:FACES[:GENUS]\n");
    return 2;
  }
  try {
    const Stopwatch started;
    std::string name;
    const Surface surface = build_surface(load(argv[1], name));
    const EdgeData<double> lengths = edge_lengths_from_positions(surface.mesh, surface.positions);
    const double load_seconds = started.seconds();

    const SurfaceStructure s = surface_structure(surface.mesh, lengths, {}, surface.positions);
    const double structure_seconds = started.seconds() - load_seconds;
    if (!s.ok()) {
      std::printf("| %s | %lld | %s: %s |\n", name.c_str(), static_cast<long long>(surface.mesh.face_count()),
                  status_name(s.status), s.reason.c_str());
      return 1;
    }
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "erlangen_bench_structure";
    render::StructureOutputOptions outputs;
    outputs.figures = false;  // figures are excluded from the ratio (issue 21)
    const Stopwatch writing;
    render::write_structure_outputs(s, folder, outputs);
    const double files_seconds = writing.seconds();
    std::filesystem::remove_all(folder);

    // The flow's mesh: the closed one (a surface with boundary is doubled); genus 0 punctures it.
    const HalfedgeMesh& flowed = s.genus == 0 ? surface.mesh : s.closed_mesh();
    const double floor = factorization_seconds(flowed);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    // Stages as surface_structure() timed them (SurfaceStructure::seconds), then the files.
    std::string stages;
    for (const auto& [stage, seconds] : s.seconds) {
      char cell[96];
      std::snprintf(cell, sizeof cell, "%s%s %.2f (%.1f×)", stages.empty() ? "" : ", ", stage.c_str(), seconds,
                    seconds / floor);
      stages += cell;
    }
    const double job = structure_seconds + files_seconds;  // the job without load and figures
    std::printf("| %s | %lld | %d | %.3f s | %.2f s | %.1f× | %.2f s | %s | %.0f MB |\n", name.c_str(),
                static_cast<long long>(flowed.face_count()), s.genus, floor, job, job / floor, load_seconds,
                stages.c_str(), usage.ru_maxrss / 1024.0);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_structure: %s\n", e.what());
    return 1;
  }
}
