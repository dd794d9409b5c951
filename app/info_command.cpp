#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/io/mesh_report_json.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace erlangen::cli {

namespace {

void print_text(const MeshReport& r, const std::string& source) {
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  std::printf("%s\n", source.c_str());
  std::printf("  vertices               %d (%d referenced)\n", r.vertices, r.referenced_vertices);
  std::printf("  edges                  %d\n", r.edges);
  std::printf("  faces                  %d (%d polygons in the file)\n", r.faces, r.polygons);
  std::printf("  components             %d\n", r.components());
  std::printf("  boundary loops         %zu", r.boundary_loop_lengths.size());
  for (std::size_t i = 0; i < r.boundary_loop_lengths.size() && i < 8; ++i)
    std::printf("%s%.6g", i ? ", " : " (lengths ", r.boundary_loop_lengths[i]);
  std::printf("%s\n", r.boundary_loop_lengths.empty() ? "" : r.boundary_loop_lengths.size() > 8 ? ", ...)" : ")");
  std::printf("  euler characteristic   %d\n", r.euler_characteristic);
  if (auto g = r.genus()) std::printf("  genus                  %d\n", *g);
  else if (!r.component_genus.empty()) {
    std::printf("  genus                  per component:");
    for (std::size_t i = 0; i < r.component_genus.size() && i < 12; ++i) std::printf(" %d", r.component_genus[i]);
    std::printf("%s\n", r.component_genus.size() > 12 ? " ..." : "");
  } else std::printf("  genus                  n/a (not an orientable manifold)\n");
  std::printf("  orientable             %s (consistently oriented: %s)\n", yes(r.orientable),
              yes(r.consistently_oriented));
  std::printf("  manifold               %s (non-manifold edges %d, vertices %d)\n", yes(r.manifold),
              r.non_manifold_edges, r.non_manifold_vertices);
  std::printf("  duplicate faces        %d\n", r.duplicate_faces);
  std::printf("  degenerate faces       %d repeated index, %d zero area\n", r.repeated_index_faces, r.zero_area_faces);
  std::printf("  corner angles          %.4g to %.4g degrees\n", r.min_angle_degrees, r.max_angle_degrees);
  std::printf("  bounding box           [%.6g, %.6g, %.6g] to [%.6g, %.6g, %.6g]\n", r.bbox_min.x(), r.bbox_min.y(),
              r.bbox_min.z(), r.bbox_max.x(), r.bbox_max.y(), r.bbox_max.z());
}

}  // namespace

Action add_info_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    std::string mesh;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  app.add_option("mesh", options->mesh, "Mesh file (.obj, .off, .ply, .stl)")->required();
  app.add_flag("--json", options->json, "Print the report as JSON (schema: docs/info.md)");
  return [options, &global]() {
    const PolygonSoup soup = read_mesh(options->mesh);
    print_warnings(soup.warnings, global);
    const MeshReport report = analyze_mesh(soup);
    if (options->json) std::cout << mesh_report_json(report, options->mesh).dump(2) << "\n";
    else print_text(report, options->mesh);
    return 0;
  };
}

}  // namespace erlangen::cli
