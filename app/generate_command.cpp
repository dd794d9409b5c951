#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace erlangen::cli {

Action add_generate_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    std::string kind;
    std::string output;
    SurfaceOptions surface;
  };
  auto o = std::make_shared<Options>();
  app.add_option("kind", o->kind, "sphere, torus, genus, disk, annulus or pants")->required();
  app.add_option("-o,--output", o->output, "Output mesh (.obj, .ply or .off)")->required();
  app.add_option("--faces", o->surface.target_faces, "Approximate face count")->capture_default_str();
  app.add_option("--genus", o->surface.genus, "Genus of the 'genus' surface (2..8)")->capture_default_str();
  app.add_option("--major-radius", o->surface.major_radius, "Torus: radius of the core circle")->capture_default_str();
  app.add_option("--minor-radius", o->surface.minor_radius, "Torus: radius of the tube")->capture_default_str();
  app.add_option("--inner-radius", o->surface.inner_radius, "Annulus: inner radius (outer is 1)")
      ->capture_default_str();
  return [o, &global]() {
    PolygonSoup soup;
    try {
      o->surface.kind = surface_kind_from_name(o->kind);
      soup = generate_surface(o->surface);
    } catch (const std::invalid_argument& e) {  // the options' ranges (builtin_surface.hpp)
      throw UsageError(e.what());
    }
    // The generator's output goes through the same validation as any input file.
    const Surface surface = build_surface(soup);
    const auto parent = std::filesystem::path(o->output).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    write_mesh(o->output, soup.positions, soup.triangles);
    if (!global.quiet)
      std::printf("%s: %s, %d vertices, %d faces\n", o->output.c_str(), soup.source.c_str(),
                  surface.mesh.vertex_count(), surface.mesh.face_count());
    return 0;
  };
}

}  // namespace erlangen::cli
