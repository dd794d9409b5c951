// erlangen structure MESH -o OUT: the whole pipeline for genus >= 2 (paper §4): canonical basis,
// hyperbolic uniformization metric on the refined mesh, the fundamental domain laid out in the
// hyperbolic plane, the Fuchsian group, a finite portion of the universal cover, and the figures.
#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/hyperbolic/klein.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

namespace erlangen::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A tile of the universal cover: the domain's image under a group element.
struct Tile {
  Eigen::Matrix3d map;
  std::string word;  // letters applied, e.g. "a1 b2^-1"
  int layer = 0;
};

// Group elements of word length <= layers whose tile is not too small (its image of the domain's
// centre stays within `max_radius` of the Poincaré disk), distinct by where they send the centre.
std::vector<Tile> cover_tiles(const FuchsianGroup& group, int layers, double max_radius) {
  std::vector<Tile> tiles = {{Eigen::Matrix3d::Identity(), "", 0}};
  std::map<std::pair<long long, long long>, int> seen;
  auto key = [](const Eigen::Matrix3d& m) {
    const std::complex<double> z = hyperboloid_to_poincare(m.col(2));
    return std::make_pair((long long)std::llround(z.real() * 1e6), (long long)std::llround(z.imag() * 1e6));
  };
  seen[key(tiles[0].map)] = 0;
  std::size_t begin = 0;
  for (int layer = 1; layer <= layers; ++layer) {
    const std::size_t end = tiles.size();
    for (std::size_t t = begin; t < end; ++t)
      for (std::size_t g = 0; g < group.generators.size(); ++g)
        for (bool inverse : {false, true}) {
          const Eigen::Matrix3d step = inverse ? lorentz_inverse(group.generators[g]) : group.generators[g];
          const Eigen::Matrix3d m = tiles[t].map * step;
          if (std::abs(hyperboloid_to_poincare(m.col(2))) > max_radius) continue;
          if (!seen.emplace(key(m), int(tiles.size())).second) continue;
          tiles.push_back({m, tiles[t].word + (tiles[t].word.empty() ? "" : " ") + group.names[g] + (inverse ? "^-1" : ""), layer});
        }
    begin = end;
  }
  return tiles;
}

// The domain's boundary vertices in counter-clockwise order.
std::vector<Index> boundary_cycle(const FundamentalDomain& domain) {
  std::vector<Index> cycle;
  for (const DomainSide& side : domain.sides)
    for (Index h : side.halfedges) cycle.push_back(domain.disk.tail(h));
  return cycle;
}

render::Scene disk_figure(const std::vector<Tile>& tiles, const FundamentalDomain& domain, const HyperbolicLayout& layout,
                          bool klein, const FuchsianGroup& group) {
  render::Scene scene;
  scene.view = {-1.05, -1.05, 1.05, 1.05};
  scene.width = scene.height = 1000;
  render::Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  const std::vector<Index> cycle = boundary_cycle(domain);
  auto project = [&](const HyperboloidPoint& p) {
    if (klein) return render::Vec2(p.x() / p.z(), p.y() / p.z());
    const std::complex<double> z = hyperboloid_to_poincare(p);
    return render::Vec2(z.real(), z.imag());
  };
  for (std::size_t t = tiles.size(); t-- > 0;) {
    render::Polygon tile;
    for (Index v : cycle) tile.points.push_back(project(tiles[t].map * layout.hyperboloid[v]));
    tile.style.filled = true;
    tile.style.fill = t == 0 ? render::Rgb{250, 250, 250} : render::categorical_color(int(t % 10));
    tile.style.opacity = t == 0 ? 1.0 : 0.55;
    tile.style.stroke = {40, 40, 40};
    tile.style.stroke_width = t == 0 ? 2.5 : 0.6;
    scene.items.push_back(tile);
  }
  // Label the central domain's sides by their generator letters.
  for (const DomainSide& side : domain.sides) {
    const Index mid = domain.disk.tail(side.halfedges[side.halfedges.size() / 2]);
    render::Text label;
    label.position = project(layout.hyperboloid[mid]) * 0.9;
    label.text = side.label;
    label.size = 16;
    label.anchor = render::TextAnchor::Middle;
    label.baseline = render::TextBaseline::Middle;
    label.bold = true;
    scene.items.push_back(label);
  }
  render::Text title;
  title.position = {-1.03, 1.0};
  title.text = std::string(klein ? "Klein" : "Poincaré") + " disk: " + std::to_string(tiles.size()) +
               " tiles of the universal cover, genus " + std::to_string(group.generators.size() / 2);
  title.size = 18;
  scene.items.push_back(title);
  return scene;
}

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

}  // namespace

Action add_structure_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    SurfaceInput input;
    FlowFlags flow;
    std::optional<long long> base_vertex;
    int layers = 3;
    double min_tile_size = 0.01;
    std::string output = "out";
  };
  auto o = std::make_shared<Options>();
  add_surface_input_flags(app, o->input);
  add_flow_flags(app, o->flow);
  app.add_option("--base-vertex", o->base_vertex, "Base point of the basis: a vertex index of the file")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--layers", o->layers, "Universal cover: group elements up to this word length")
      ->check(CLI::Range(0, 6))
      ->capture_default_str();
  app.add_option("--min-tile-size", o->min_tile_size,
                 "Universal cover: skip tiles whose centre lies within this distance of the unit circle")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app.add_option("-o,--output", o->output, "Output folder")->capture_default_str();
  return [o, &global]() {
    auto progress = [&](const std::string& stage) {
      if (!global.quiet) std::fprintf(stderr, "structure: %s\n", stage.c_str());
    };
    const Clock::time_point start = Clock::now();
    nlohmann::json seconds;
    SurfaceWithMetric input = load_surface_with_metric(o->input, o->flow, global);
    seconds["load"] = since(start);
    const std::filesystem::path out(o->output);
    std::filesystem::create_directories(out);

    // A surface with boundary is replaced by its double.
    HalfedgeMesh closed = input.surface.mesh;
    EdgeData<double> lengths = input.lengths;
    const bool doubled = closed.boundary_loop_count() > 0;
    if (doubled) {
      const DoubleCover dc = double_cover(input.surface.mesh);
      closed = dc.mesh;
      lengths = EdgeData<double>(closed);
      for (Index e = 0; e < closed.edge_count(); ++e) lengths[e] = input.lengths[dc.original_edge[e]];
    }
    const int genus = (2 - closed.euler_characteristic()) / 2;
    if (genus < 2)
      throw TopologyError(location_prefix(o->input.mesh_path) + "structure needs genus >= 2 (hyperbolic), this surface" +
                          (doubled ? "'s double" : "") + " has genus " + std::to_string(genus) +
                          " (genus 0 and 1 are not implemented yet)");

    progress("canonical basis");
    Clock::time_point t = Clock::now();
    CanonicalBasisOptions basis_options;
    if (o->base_vertex) basis_options.base_vertex = Index(*o->base_vertex);
    const CanonicalBasis basis = canonical_basis(closed, lengths, basis_options);
    if (basis.status != CanonicalBasisStatus::Ok)
      throw SolverError("canonical basis: " + canonical_basis_status_message(basis.status) + ": " + basis.reason);
    seconds["basis"] = since(t);

    progress("Ricci flow");
    t = Clock::now();
    UniformizationOptions uniform;
    uniform.scheme = conformal_scheme_from_name(o->flow.scheme);
    uniform.flow = flow_options(o->flow, global);
    const Uniformization metric = uniformize(basis.refined.mesh, basis.refined.lengths, uniform);
    end_progress(global);
    seconds["flow"] = since(t);
    if (!metric.flow.converged())
      throw SolverError("the flow did not converge (" + std::string(flow_status_name(metric.flow.status)) + "): " +
                        metric.flow.reason);
    if (metric.flow.triangulation)
      throw SolverError("the vertex-scaling flow flipped " + std::to_string(metric.flow.flips) +
                        " edges: the layout of the input's faces in the intrinsic triangulation (the correspondence) is "
                        "not implemented yet; use --scheme vertex-scaling-fixed or circle-packing");

    progress("layout and Fuchsian group");
    t = Clock::now();
    const FundamentalDomain domain = fundamental_domain(basis);
    const auto edge_length = [&](Index h) { return metric.flow.lengths[HalfedgeMesh::edge(domain.surface_halfedge[h])]; };
    const HyperbolicLayout layout = layout_hyperbolic_disk(domain.disk, edge_length);
    const FuchsianGroup group = fuchsian_group(domain, layout, edge_length);
    seconds["layout_and_group"] = since(t);

    progress("universal cover and figures");
    t = Clock::now();
    const std::vector<Tile> tiles = cover_tiles(group, o->layers, 1.0 - o->min_tile_size);
    nlohmann::json files = nlohmann::json::array();
    for (bool klein : {false, true}) {
      const render::Scene figure = disk_figure(tiles, domain, layout, klein, group);
      const std::string stem = klein ? "klein" : "poincare";
      render::write_svg(figure, (out / (stem + ".svg")).string());
      render::write_png(figure, (out / (stem + ".png")).string());
      files.push_back(stem + ".svg");
      files.push_back(stem + ".png");
    }
    // The domain as a planar mesh in each disk, textured with that disk's figure (the figure's
    // square [-1.05, 1.05]^2 is the texture's [0, 1]^2).
    for (bool klein : {false, true}) {
      std::vector<Vec3> planar;
      MeshAttributes attributes;
      for (Index v = 0; v < domain.disk.vertex_count(); ++v) {
        const HyperboloidPoint& p = layout.hyperboloid[v];
        const double x = klein ? p.x() / p.z() : layout.poincare[v].real();
        const double y = klein ? p.y() / p.z() : layout.poincare[v].imag();
        planar.push_back(Vec3(x, y, 0));
        attributes.texcoords.push_back({(x + 1.05) / 2.1, (y + 1.05) / 2.1});
      }
      attributes.texture_image = klein ? "klein.png" : "poincare.png";
      const std::string name = klein ? "domain_klein.obj" : "domain_poincare.obj";
      write_obj((out / name).string(), planar, domain.disk.triangles(), attributes);
      files.push_back(name);
    }
    seconds["figures"] = since(t);

    nlohmann::json j;
    j["topology"] = {{"vertices", input.surface.mesh.vertex_count()},
                     {"faces", input.surface.mesh.face_count()},
                     {"genus", genus},
                     {"boundary_loops", input.surface.mesh.boundary_loop_count()},
                     {"doubled", doubled},
                     {"refined_faces", basis.refined.mesh.face_count()}};
    j["geometry"] = background_name(metric.background);
    nlohmann::json flow = uniformization_json(metric, o->flow);
    flow.erase("history");
    flow.erase("files");
    j["flow"] = flow;
    j["fundamental_group"] = {{"generators", basis.names}, {"relation", relation_string(genus)},
                              {"base_vertex", basis.base_vertex}};
    nlohmann::json generators = nlohmann::json::array();
    for (std::size_t g = 0; g < group.generators.size(); ++g) {
      const hyperbolic::Mobius m = hyperbolic::mobius_from_klein(group.generators[g]);
      const hyperbolic::PaperMobius paper = m.to_paper();
      generators.push_back({{"name", group.names[g]},
                            {"poincare", {{"rotation", {paper.rotation.real(), paper.rotation.imag()}},
                                          {"z0", {paper.z0.real(), paper.z0.imag()}}}},
                            {"su11", {{{m.a().real(), m.a().imag()}, {m.b().real(), m.b().imag()}},
                                      {{m.b().real(), -m.b().imag()}, {m.a().real(), -m.a().imag()}}}},
                            {"klein", matrix_json(group.generators[g])},
                            {"trace", m.trace()},
                            {"translation_length", m.translation_length()}});
    }
    j["fuchsian_group"] = generators;
    j["relation_residual"] = group.relation_residual;
    j["layout"] = {{"max_side_mismatch", group.max_side_mismatch},
                   {"max_relative_edge_error", layout.max_relative_edge_error},
                   {"domain_area", metric.flow.total_area},
                   {"tiles", tiles.size()}};
    j["atlas"] = nullptr;  // the hyperbolic and real projective atlases are not implemented yet
    files.push_back("structure.json");
    j["files"] = files;
    j["seconds"] = seconds;
    std::ofstream((out / "structure.json").string()) << j.dump(2) << "\n";
    if (!global.quiet)
      std::printf("%s: genus %d, relation residual %.2g, side mismatch %.2g, %zu tiles, %.2f s\n", o->output.c_str(), genus,
                  group.relation_residual, group.max_side_mismatch, tiles.size(), since(start));
    return 0;
  };
}

}  // namespace erlangen::cli
