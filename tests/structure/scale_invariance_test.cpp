// A uniformization does not depend on the mesh's scale: the built-in surfaces scaled by 1e-150 to
// 1e150 give the genus, modulus, translation lengths and residuals they give at scale 1, through
// the library and through every command of the CLI.
#include "erlangen/structure/surface_structure.hpp"

#include "erlangen/io/write_mesh.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

namespace erlangen {
namespace {

PolygonSoup builtin(SurfaceKind kind, long faces) {
  SurfaceOptions options;
  options.kind = kind;
  options.target_faces = faces;
  return generate_surface(options);
}

PolygonSoup scaled(PolygonSoup soup, double factor) {
  for (Vec3& p : soup.positions) p *= factor;
  return soup;
}

// `base_vertex`: a symmetric surface (the torus of revolution) has many equally central vertices,
// among which rounding chooses; the scaled runs take the one the unscaled run chose.
SurfaceStructure structure_of(const PolygonSoup& soup, std::optional<Index> base_vertex = std::nullopt) {
  const Surface s = build_surface(soup);  // its zero-area test is relative: no face is refused
  StructureOptions options;
  options.base_vertex = base_vertex;
  return surface_structure(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), options, s.positions);
}

constexpr double kScales[] = {1e-150, 1e-30, 1e30, 1e150};

TEST(ScaleInvariance, TheStructureOfEveryGenusIsTheSameAtEveryScale) {
  const PolygonSoup sphere = builtin(SurfaceKind::Sphere, 1000), torus = builtin(SurfaceKind::Torus, 1000);
  const PolygonSoup genus2 = test::genus_soup(2, 1000);
  const SurfaceStructure s0 = structure_of(sphere), t0 = structure_of(torus), g0 = structure_of(genus2);
  ASSERT_TRUE(s0.ok() && t0.ok() && g0.ok()) << s0.reason << t0.reason << g0.reason;
  for (const double factor : kScales) {
    SCOPED_TRACE(factor);
    const SurfaceStructure s = structure_of(scaled(sphere, factor));
    ASSERT_TRUE(s.ok()) << s.reason;
    EXPECT_NE(s.length_scale, 1.0);  // normalized by a power of two
    EXPECT_NEAR(s.spherical()->map.angle_distortion.mean, s0.spherical()->map.angle_distortion.mean, 1e-9);
    EXPECT_LT(s.spherical()->atlas.max_transition_residual, 1e-9);

    const SurfaceStructure t = structure_of(scaled(torus, factor), t0.flat()->basis.base_vertex);
    ASSERT_TRUE(t.ok()) << t.reason;
    EXPECT_EQ(t.genus, 1);
    EXPECT_LT(std::abs(t.flat()->lattice.reduced.tau - t0.flat()->lattice.reduced.tau), 1e-9);
    // The holomorphic form is another discretization of the modulus, on the refined mesh, which
    // follows the loops; equally short loops of the symmetric torus are chosen by rounding, so it
    // moves within its own discretization error (the gap to the metric's exact tau).
    EXPECT_LE(std::abs(t.flat()->holomorphic.reduced.tau - t0.flat()->holomorphic.reduced.tau),
              std::abs(t0.flat()->lattice.reduced.tau - t0.flat()->holomorphic.reduced.tau));
    EXPECT_LT(t.flat()->lattice.max_side_mismatch, 1e-9);

    const SurfaceStructure g = structure_of(scaled(genus2, factor), g0.hyperbolic()->basis.base_vertex);
    ASSERT_TRUE(g.ok()) << g.reason;
    EXPECT_EQ(g.genus, 2);
    const FuchsianGroup &a = g.hyperbolic()->group, &b = g0.hyperbolic()->group;
    EXPECT_LT(a.relation_residual, 1e-9);
    EXPECT_LT(a.max_side_mismatch, 1e-9);
    ASSERT_EQ(a.generators.size(), b.generators.size());
    for (std::size_t k = 0; k < a.generators.size(); ++k)
      EXPECT_NEAR(su11_lift(a.quad_generators[k]).translation_length,
                  su11_lift(b.quad_generators[k]).translation_length,
                  1e-9 * su11_lift(b.quad_generators[k]).translation_length);
  }
}

TEST(ScaleInvariance, TheMeshReportSeesNoZeroAreaFaceAtAnyScale) {
  const PolygonSoup torus = builtin(SurfaceKind::Torus, 1000);
  const MeshReport r0 = analyze_mesh(torus);
  for (const double factor : kScales) {
    const MeshReport r = analyze_mesh(scaled(torus, factor));
    EXPECT_EQ(r.zero_area_faces, 0) << factor;
    EXPECT_NEAR(r.min_angle_degrees, r0.min_angle_degrees, 1e-9) << factor;
  }
}

// Every command on the files themselves.
TEST(ScaleInvariance, EveryCommandAcceptsTheScaledSurfaces) {
  const std::filesystem::path dir = test::temp_dir("scale_invariance_cli");
  const PolygonSoup torus = builtin(SurfaceKind::Torus, 1000);
  write_obj((dir / "t1.obj").string(), torus.positions, torus.triangles);
  ASSERT_EQ(test::run_cli({"structure", (dir / "t1.obj").string(), "-o", (dir / "o1").string(), "-q"}).exit_code, 0);
  const nlohmann::json tau1 = nlohmann::json::parse(test::slurp(dir / "o1" / "structure.json"))["lattice"]["tau"];
  for (const double factor : {1e-150, 1e100, 1e150}) {
    SCOPED_TRACE(factor);
    const PolygonSoup t = scaled(torus, factor);
    const std::string file = (dir / "t.obj").string();
    write_obj(file, t.positions, t.triangles);
    for (const std::vector<std::string>& args : {std::vector<std::string>{"info", file, "--json"},
                                                 {"check", file},
                                                 {"flow", file, "-o", (dir / "flow").string(), "-q"},
                                                 {"basis", file, "-o", (dir / "basis").string(), "-q"},
                                                 {"structure", file, "-o", (dir / "s").string(), "-q"}}) {
      const test::CliResult r = test::run_cli(args);
      EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    }
    const nlohmann::json tau = nlohmann::json::parse(test::slurp(dir / "s" / "structure.json"))["lattice"]["tau"];
    EXPECT_NEAR(tau[0].get<double>(), tau1[0].get<double>(), 1e-9);
    EXPECT_NEAR(tau[1].get<double>(), tau1[1].get<double>(), 1e-9);
  }
}

}  // namespace
}  // namespace erlangen
