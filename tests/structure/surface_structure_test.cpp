#include "erlangen/structure/surface_structure.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/structure_json.hpp"
#include "erlangen/render/structure_outputs.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace erlangen {
namespace {

PolygonSoup builtin(SurfaceKind kind, long faces) {
  SurfaceOptions options;
  options.kind = kind;
  options.target_faces = faces;
  return generate_surface(options);
}

struct StructureCase {
  Surface surface;
  EdgeData<double> lengths;
  SurfaceStructure s;
};

StructureCase run(const PolygonSoup& soup, const StructureOptions& options = {}, bool with_positions = true) {
  StructureCase r;
  r.surface = build_surface(soup);
  r.lengths = edge_lengths_from_positions(r.surface.mesh, r.surface.positions);
  r.s = surface_structure(r.surface.mesh, r.lengths, options,
                          with_positions ? std::span<const Vec3>(r.surface.positions) : std::span<const Vec3>());
  return r;
}

TEST(SurfaceStructure, EveryGenusGoesThroughOneCall) {
  const StructureCase sphere = run(builtin(SurfaceKind::Sphere, 2000));
  ASSERT_TRUE(sphere.s.ok()) << sphere.s.reason;
  EXPECT_EQ(sphere.s.genus, 0);
  ASSERT_NE(sphere.s.spherical(), nullptr);
  EXPECT_TRUE(sphere.s.spherical()->map.converged());
  EXPECT_LT(sphere.s.spherical()->atlas.max_transition_residual, 1e-9);
  EXPECT_FALSE(sphere.s.metric.has_value());  // genus 0 keeps its own flow in the map

  const StructureCase torus = run(builtin(SurfaceKind::Torus, 2000));
  ASSERT_TRUE(torus.s.ok()) << torus.s.reason;
  ASSERT_NE(torus.s.flat(), nullptr);
  const FlatStructure& flat = *torus.s.flat();
  EXPECT_GT(flat.lattice.reduced.tau.imag(), 0.5);
  EXPECT_LT(flat.lattice.max_side_mismatch, 1e-9);
  EXPECT_LT(flat.tau_gap, 1e-2);  // the holomorphic form's modulus agrees
  EXPECT_EQ(flat.atlas.uncovered_faces, 0);

  const StructureCase genus2 = run(test::genus_soup(2, 3000));
  ASSERT_TRUE(genus2.s.ok()) << genus2.s.reason;
  ASSERT_NE(genus2.s.hyperbolic(), nullptr);
  const HyperbolicStructure& h = *genus2.s.hyperbolic();
  EXPECT_EQ(h.group.generators.size(), 4u);
  EXPECT_LT(h.group.relation_residual, 1e-9);
  EXPECT_LT(h.group.max_side_mismatch, 1e-9);
  EXPECT_NEAR(genus2.s.metric->flow.total_area, 4 * std::numbers::pi, 1e-9);
  EXPECT_TRUE(h.atlas.outcome(1e-9).ok()) << h.atlas.outcome(1e-9).reason;
  EXPECT_GT(h.cover.tiles.size(), 1u);
  EXPECT_NEAR(h.geodesic.area, 4 * std::numbers::pi, 1e-8);
  ASSERT_EQ(h.attempts.size(), 1u);
  EXPECT_EQ(h.attempts[0].base_vertex, h.basis.base_vertex);
}

TEST(SurfaceStructure, SurfacesWithBoundaryAreDoubled) {
  const StructureCase disk = run(builtin(SurfaceKind::Disk, 1000));
  ASSERT_TRUE(disk.s.ok()) << disk.s.reason;
  EXPECT_TRUE(disk.s.doubled);
  ASSERT_NE(disk.s.spherical(), nullptr);
  ASSERT_EQ(disk.s.spherical()->boundary_curves.size(), 1u);
  // The double's mirror line is a great circle.
  EXPECT_LT(disk.s.spherical()->boundary_curves[0].max_distance_from_great_circle, 1e-8);

  const StructureCase annulus = run(builtin(SurfaceKind::Annulus, 1000));
  ASSERT_TRUE(annulus.s.ok()) << annulus.s.reason;
  EXPECT_EQ(annulus.s.genus, 1);
  ASSERT_NE(annulus.s.flat(), nullptr);
  ASSERT_EQ(annulus.s.flat()->boundary_curves.size(), 2u);
  for (const FlatBoundaryCurve& c : annulus.s.flat()->boundary_curves) {
    EXPECT_TRUE(c.closed);
    EXPECT_LT(c.max_geodesic_curvature, 1e-9);  // the boundary is geodesic on the flat double
  }

  const StructureCase pants = run(builtin(SurfaceKind::Pants, 2000));
  ASSERT_TRUE(pants.s.ok()) << pants.s.reason;
  EXPECT_EQ(pants.s.genus, 2);
  ASSERT_TRUE(pants.s.metric->double_report.has_value());
  EXPECT_LT(pants.s.metric->double_report->boundary_geodesic_curvature, 1e-9);
  EXPECT_LT(pants.s.hyperbolic()->group.relation_residual, 1e-9);
}

TEST(SurfaceStructure, AnUnconvergedFlowIsAStatusWithItsReason) {
  StructureOptions options;
  options.flow.max_iterations = 1;
  const StructureCase r = run(test::genus_soup(2, 2000), options);
  EXPECT_EQ(r.s.status, Status::NotConverged);
  EXPECT_NE(r.s.reason.find("did not converge (max_iterations)"), std::string::npos) << r.s.reason;
  // What was computed before the failure is kept; nothing after it pretends to be there.
  ASSERT_TRUE(r.s.metric.has_value());
  EXPECT_EQ(r.s.metric->flow.iterations, 1);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.s.geometry));
  EXPECT_THROW(render::write_structure_outputs(r.s, test::temp_dir("unconverged")), std::invalid_argument);
}

TEST(SurfaceStructure, OptionsThatDoNotFitTheSurfaceAreInputErrors) {
  const Surface g2 = build_surface(test::genus_soup(2, 1000));
  const EdgeData<double> lengths = edge_lengths_from_positions(g2.mesh, g2.positions);
  StructureOptions puncture;
  puncture.puncture_vertex = 0;
  EXPECT_THROW(surface_structure(g2.mesh, lengths, puncture), InputError);
  StructureOptions base;
  base.base_vertex = g2.mesh.vertex_count();
  EXPECT_THROW(surface_structure(g2.mesh, lengths, base), InputError);
  EXPECT_THROW(surface_structure(g2.mesh, EdgeData<double>()), InputError);
  const std::vector<Vec3> too_few(3, Vec3::Zero());
  EXPECT_THROW(surface_structure(g2.mesh, lengths, {}, too_few), InputError);

  const Surface sphere = build_surface(builtin(SurfaceKind::Sphere, 1000));
  StructureOptions packing;
  packing.scheme = ConformalScheme::CirclePacking;
  try {
    surface_structure(sphere.mesh, edge_lengths_from_positions(sphere.mesh, sphere.positions), packing);
    ADD_FAILURE() << "circle packing at genus 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("genus 0 is mapped to the sphere by vertex scaling only"), std::string::npos)
        << e.what();
  }
}

TEST(SurfaceStructure, ProgressNamesTheStagesInOrder) {
  StructureOptions options;
  std::vector<std::string> stages;
  options.progress = [&](std::string_view stage, double) { stages.emplace_back(stage); };
  const StructureCase r = run(test::genus_soup(2, 2000), options);
  ASSERT_TRUE(r.s.ok()) << r.s.reason;
  const auto at = [&](const std::string& name) {
    return std::find(stages.begin(), stages.end(), name) - stages.begin();
  };
  ASSERT_LT(at("Ricci flow"), std::ptrdiff_t(stages.size()));
  EXPECT_LT(at("Ricci flow"), at("canonical basis"));
  EXPECT_LT(at("canonical basis"), at("layout and Fuchsian group"));
  EXPECT_LT(at("layout and Fuchsian group"), at("atlases"));
  EXPECT_LT(at("atlases"), std::ptrdiff_t(stages.size()));
  for (const char* key : {"flow", "basis", "loop_shortening", "layout_and_group", "atlas"})
    EXPECT_TRUE(r.s.seconds.contains(key)) << key;
}

// Lengths alone (an intrinsic metric): the same group as from the positions, every output but
// the picture of the surface itself.
TEST(SurfaceStructure, AnIntrinsicMetricNeedsNoPositions) {
  const PolygonSoup soup = test::genus_soup(2, 2000);
  StructureOptions options;
  options.metric_source = MetricSource::Lengths;
  const StructureCase intrinsic = run(soup, options, /*with_positions=*/false);
  ASSERT_TRUE(intrinsic.s.ok()) << intrinsic.s.reason;
  EXPECT_EQ(intrinsic.s.metric_source, MetricSource::Lengths);
  EXPECT_TRUE(intrinsic.s.closed_positions.empty());
  const StructureCase placed = run(soup);
  ASSERT_TRUE(placed.s.ok()) << placed.s.reason;
  const FuchsianGroup &a = intrinsic.s.hyperbolic()->group, &b = placed.s.hyperbolic()->group;
  ASSERT_EQ(a.generators.size(), b.generators.size());
  for (std::size_t g = 0; g < a.generators.size(); ++g) EXPECT_EQ(a.generators[g], b.generators[g]) << g;
  const std::vector<std::string> files = render::write_structure_outputs(intrinsic.s, test::temp_dir("intrinsic"));
  EXPECT_EQ(std::count(files.begin(), files.end(), "surface.png"), 0);
  EXPECT_EQ(std::count(files.begin(), files.end(), "poincare.png"), 1);
  EXPECT_EQ(std::count(files.begin(), files.end(), "atlas.json"), 1);
  EXPECT_EQ(files.back(), "structure.json");
}

// The smallest closed surfaces: a tetrahedron and an octahedron are subdivided (exactly, in their
// metric) until the punctured disk has interior vertices and every face fits a cube chart.
TEST(SurfaceStructure, TheTetrahedronAndTheOctahedronGetTheirAtlas) {
  PolygonSoup tetrahedron, octahedron;
  tetrahedron.positions = {Vec3(1, 1, 1), Vec3(-1, -1, 1), Vec3(-1, 1, -1), Vec3(1, -1, -1)};
  tetrahedron.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  octahedron.positions = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  octahedron.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& [soup, rounds] : {std::pair{tetrahedron, 2}, std::pair{octahedron, 1}}) {
    const StructureCase r = run(soup);
    ASSERT_TRUE(r.s.ok()) << r.s.reason;
    const SphericalStructure& sphere = *r.s.spherical();
    EXPECT_EQ(sphere.subdivisions, rounds);
    EXPECT_GE(sphere.closed.vertex_count(), 12);
    EXPECT_EQ(sphere.map.inverted_faces, 0);
    EXPECT_LT(sphere.atlas.max_transition_residual, 1e-12);
    // The input's vertices keep their indices: a centred map of these symmetric solids is their
    // radial projection up to a rotation, so the distances between the images are the projection's.
    for (std::size_t i = 0; i < soup.positions.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_NEAR((sphere.map.positions[i] - sphere.map.positions[j]).norm(),
                    (soup.positions[i].normalized() - soup.positions[j].normalized()).norm(), 1e-6)
            << i << " " << j;
  }
}

// Too small a surface with boundary is refused with the reason, not with an internal message.
TEST(SurfaceStructure, ASingleTriangleIsRefusedWithTheReason) {
  PolygonSoup triangle;
  triangle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  triangle.triangles = {{0, 1, 2}};
  const StructureCase r = run(triangle);
  EXPECT_EQ(r.s.status, Status::InvalidInput);
  EXPECT_NE(r.s.reason.find("the surface's double has 3 vertices, too few for the map to the sphere"),
            std::string::npos)
      << r.s.reason;
}

// The CLI is a client of surface_structure(): on real meshes of each genus it must write what the
// library computes. Counts, names, flags and words must be equal; numbers equal to 1e-9 (relative,
// or absolute for residuals and errors, which the targets bound by 1e-9): the CLI re-executes itself
// with its own BLAS threads, so the factorizations round differently, but a drift in the pipeline
// (another base vertex, scheme, precision path or tile set) changes counts or numbers far more.
// Timings and the flow's reason (which quotes max |K|) are not compared.
void expect_same_document(const nlohmann::json& a, const nlohmann::json& b, const std::string& path, int& differences) {
  if (differences > 20) return;
  const auto differ = [&](const std::string& what) {
    ++differences;
    ADD_FAILURE() << path << ": " << what << ": " << a.dump().substr(0, 200) << " vs " << b.dump().substr(0, 200);
  };
  if (a.is_number_float() || b.is_number_float()) {
    if (!a.is_number() || !b.is_number()) return differ("type");
    const double x = a.get<double>(), y = b.get<double>();
    if (!(std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)}))) differ("number");
  } else if (a.is_object()) {
    if (!b.is_object()) return differ("type");
    for (const auto& [key, value] : a.items()) {
      if (key.find("seconds") != std::string::npos || key == "timings" || key == "reason") continue;
      if (!b.contains(key)) {
        differ("only in the CLI's: " + key);
        continue;
      }
      expect_same_document(value, b[key], path + "." + key, differences);
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) differ("only in the library's: " + key);
  } else if (a.is_array()) {
    if (!b.is_array() || a.size() != b.size()) return differ("array size");
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same_document(a[i], b[i], path + "[" + std::to_string(i) + "]", differences);
  } else if (a != b) {
    differ("value");
  }
}

TEST(SharedMeshesStructure, TheCliWritesWhatTheLibraryComputes) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  for (const char* name : {"eight.off", "torus.obj", "spot.obj"}) {
    const std::filesystem::path mesh = test::shared_mesh_dir() / name;
    const std::filesystem::path out = test::temp_dir(std::string("cli_vs_library_") + name);
    const test::CliResult cli = test::run_cli({"structure", mesh.string(), "-o", out.string(), "-q"});
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    nlohmann::json from_cli = nlohmann::json::parse(test::slurp(out / "structure.json"));

    const Surface surface = build_surface(read_mesh(mesh.string()));
    const SurfaceStructure s = surface_structure(
        surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions), {}, surface.positions);
    ASSERT_TRUE(s.ok()) << name << ": " << s.reason;
    const nlohmann::json from_library = structure_json(s, from_cli["files"].get<std::vector<std::string>>(), {});
    int differences = 0;
    expect_same_document(from_cli, from_library, name, differences);
    if (const HyperbolicStructure* h = s.hyperbolic()) {
      EXPECT_LT(h->group.relation_residual, 1e-9) << name;
      EXPECT_LT(from_cli["relation_residual"].get<double>(), 1e-9) << name;
    }
  }
}

}  // namespace
}  // namespace erlangen
