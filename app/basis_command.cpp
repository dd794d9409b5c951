// erlangen basis MESH -o OUT: the canonical fundamental-group basis (paper §2.4 and
// §4.1 step 1) alone. Writes OUT/basis.json, OUT/loops.ply (the refined surface with the loops
// coloured) and OUT/fundamental_domain.obj (the surface cut along the loops, a disk).
#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/topology/basis_check.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace erlangen::cli {

Action add_basis_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    SurfaceInput input;
    std::optional<long long> base_vertex;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  add_surface_input_flags(app, o->input);
  app.add_option("--base-vertex", o->base_vertex,
                 "Base point of the loops: a vertex index of the file (default: a vertex near the middle)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-o,--output", o->output, "Output folder")->required();
  return [o, &global]() {
    const Surface surface = load_surface(o->input, global);
    const std::filesystem::path out(o->output);

    // A surface with boundary is replaced by its double (genus 2g + b - 1); its vertices map back
    // to the surface's, and those to the file's.
    const bool doubled = surface.mesh.boundary_loop_count() > 0;
    HalfedgeMesh closed;
    std::vector<Index> to_surface;  // closed vertex -> surface vertex
    if (doubled) {
      DoubleCover dc = double_cover(surface.mesh);
      closed = std::move(dc.mesh);
      to_surface = std::move(dc.original_vertex);
    } else {
      closed = surface.mesh;
      for (Index v = 0; v < closed.vertex_count(); ++v) to_surface.push_back(v);
    }
    std::vector<Vec3> positions;
    for (Index v : to_surface) positions.push_back(surface.positions[v]);
    const EdgeData<double> lengths = edge_lengths_from_positions(closed, positions);

    CanonicalBasisOptions options;
    if (o->base_vertex) {
      for (Index v = 0; v < closed.vertex_count() && !options.base_vertex; ++v)
        if ((long long)surface.input_vertex[to_surface[v]] == *o->base_vertex) options.base_vertex = v;
      if (!options.base_vertex)
        throw InputError(o->input.mesh_path + ": --base-vertex " + std::to_string(*o->base_vertex) +
                         " is not a vertex of the surface");
    }
    const CanonicalBasis basis = canonical_basis(closed, lengths, options);
    if (basis.status != CanonicalBasisStatus::Ok) throw TopologyError(o->input.mesh_path + ": " + basis.reason);
    const FundamentalDomain domain = fundamental_domain(basis);
    std::filesystem::create_directories(out);

    // Refined vertices placed on the closed input mesh by their barycentric coordinates.
    const RefinedMesh& r = basis.refined;
    std::vector<Vec3> refined_positions;
    for (const SurfacePoint& p : r.input_point) {
      const Triangle t = closed.face_vertices(p.face);
      refined_positions.push_back(p.bary[0] * positions[t[0]] + p.bary[1] * positions[t[1]] +
                                  p.bary[2] * positions[t[2]]);
    }
    auto file_vertex = [&](Index refined_vertex) -> nlohmann::json {
      const Index v = r.input_point[refined_vertex].input_vertex;
      if (v == kInvalidIndex) return nullptr;
      return surface.input_vertex[to_surface[v]];
    };

    nlohmann::json j;
    j["input"] = o->input.mesh_path;
    j["double_cover"] = doubled;
    j["genus"] = basis.genus;
    j["base_vertex"] = file_vertex(basis.base_vertex);
    j["fundamental_group"] = {{"generators", generator_names(basis.genus)}, {"relation", relation_string(basis.genus)}};
    j["refined_mesh"] = {
        {"vertices", r.mesh.vertex_count()}, {"faces", r.mesh.face_count()}, {"input_faces", closed.face_count()}};
    j["cut_and_paste_steps"] = basis.cut_and_paste_steps;
    j["loops"] = nlohmann::json::array();
    for (std::size_t i = 0; i < basis.loops.size(); ++i) {
      const SurfaceLoop& loop = basis.loops[i];
      nlohmann::json input_vertices = nlohmann::json::array();
      for (Index v : loop.vertices) input_vertices.push_back(file_vertex(v));
      j["loops"].push_back({{"name", basis.names[i]},
                            {"length", loop.length},
                            {"vertices", loop.vertices},
                            {"input_vertices", input_vertices}});
    }
    // From the independent checker, not the construction's bookkeeping.
    j["intersection_matrix"] = algebraic_intersection_matrix(r.mesh, basis.loops);
    j["fundamental_domain"] = {{"boundary_word", boundary_word(domain)},
                               {"vertices", domain.disk.vertex_count()},
                               {"faces", domain.disk.face_count()},
                               {"euler_characteristic", domain.disk.euler_characteristic()}};

    // loops.ply: loop vertices in the loop's categorical colour, the base black, the rest grey.
    std::vector<Triangle> triangles;
    for (Index f = 0; f < r.mesh.face_count(); ++f) triangles.push_back(r.mesh.face_vertices(f));
    MeshAttributes attributes;
    attributes.vertex_colors.assign(r.mesh.vertex_count(), Color{200, 200, 200});
    for (std::size_t i = 0; i < basis.loops.size(); ++i)
      for (Index v : basis.loops[i].vertices) attributes.vertex_colors[v] = render::categorical_color(int(i));
    attributes.vertex_colors[basis.base_vertex] = Color{0, 0, 0};
    write_ply((out / "loops.ply").string(), refined_positions, triangles, attributes);

    std::vector<Vec3> disk_positions;
    for (Index v : domain.surface_vertex) disk_positions.push_back(refined_positions[v]);
    std::vector<Triangle> disk_triangles;
    for (Index f = 0; f < domain.disk.face_count(); ++f) disk_triangles.push_back(domain.disk.face_vertices(f));
    write_obj((out / "fundamental_domain.obj").string(), disk_positions, disk_triangles);

    j["files"] = {"basis.json", "loops.ply", "fundamental_domain.obj"};
    write_text_file((out / "basis.json").string(), j.dump(2) + "\n");
    if (!global.quiet)
      std::printf("%s: genus %d%s, %zu loops through vertex %s, %lld -> %lld faces after refinement\n",
                  o->output.c_str(), basis.genus, doubled ? " (double cover)" : "", basis.loops.size(),
                  j["base_vertex"].dump().c_str(), (long long)closed.face_count(), (long long)r.mesh.face_count());
    return 0;
  };
}

}  // namespace erlangen::cli
