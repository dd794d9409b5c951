#include "erlangen/render/viewer_page.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/render/structure_outputs.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include "../structure_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace erlangen {
namespace {

nlohmann::json payload_of(const std::string& page) {
  const std::string open = "<script id=\"erlangen-data\" type=\"application/json\">";
  const std::size_t at = page.find(open);
  EXPECT_NE(at, std::string::npos);
  const std::size_t end = page.find("</script>", at);
  return nlohmann::json::parse(page.substr(at + open.size(), end - at - open.size()));
}

const test::StructureRun& genus_two() {
  static const test::StructureRun r = test::structure_run(2, 2000);
  return r;
}

TEST(RenderViewerPage, OneSelfContainedPageWithThePayloadTheScriptsNeed) {
  const SurfaceStructure& s = genus_two().structure;
  ASSERT_TRUE(s.ok()) << s.reason;
  const std::string page = render::viewer_page(s);
  for (const char* marker : {"/*ERLANGEN_STYLE*/", "/*ERLANGEN_SCRIPT*/", "/*ERLANGEN_DATA*/"})
    EXPECT_EQ(page.find(marker), std::string::npos) << marker;
  // Nothing is fetched: no external scripts, styles or module imports.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("from './math.js'"), std::string::npos);
  EXPECT_EQ(page.find("\nexport "), std::string::npos);
  const nlohmann::json p = payload_of(page);
  EXPECT_EQ(p["geometry"], "hyperbolic");
  EXPECT_EQ(p["genus"], 2);
  EXPECT_TRUE(p["decimation"].is_null());
  const HyperbolicStructure& h = *s.hyperbolic();
  // The surface is the domain's disk: its vertices (3 coordinates each, and a disk point each), its faces.
  const auto& surface = p["surface"];
  EXPECT_EQ(surface["positions"].size(), 3 * std::size_t(h.domain.disk.vertex_count()));
  EXPECT_EQ(surface["disk"].size(), 2 * std::size_t(h.domain.disk.vertex_count()));
  EXPECT_EQ(surface["faces"].size(), 3 * std::size_t(h.domain.disk.face_count()));
  for (std::size_t v = 0; v < std::size_t(h.domain.disk.vertex_count()); v += 97)
    EXPECT_NEAR(surface["disk"][2 * v].get<double>(), h.layout.poincare[v].real(), 1e-9);
  EXPECT_EQ(p["tiles"].size(), h.cover.tiles.size());
  EXPECT_EQ(p["tiles"][0]["word"], "1");
  EXPECT_EQ(p["generators"].size(), 4u);
  EXPECT_EQ(p["domain"]["sides"].size(), 8u);
  EXPECT_EQ(p["loops"].size(), 4u);
}

TEST(RenderViewerPage, AboveMaxFacesTheSurfaceIsDecimatedAndThePageSaysSo) {
  const SurfaceStructure& s = genus_two().structure;
  ASSERT_TRUE(s.ok());
  render::ViewerOptions options;
  options.max_faces = 1000;  // of ~2000: the domain's boundary vertices stay, a strip of faces along it
  const nlohmann::json p = payload_of(render::viewer_page(s, options));
  ASSERT_FALSE(p["decimation"].is_null());
  const std::size_t shown = p["decimation"]["shown_faces"], input = p["decimation"]["input_faces"];
  EXPECT_EQ(input, std::size_t(s.hyperbolic()->domain.disk.face_count()));
  EXPECT_LE(shown, 1000u);
  EXPECT_GE(shown, 250u);
  const std::size_t vertices = p["surface"]["disk"].size() / 2;
  EXPECT_EQ(p["surface"]["faces"].size(), 3 * shown);
  for (const auto& v : p["surface"]["faces"]) EXPECT_LT(v.get<std::size_t>(), vertices);
  // The boundary's vertices keep their disk points: the domain and the tiles are kept whole.
  EXPECT_EQ(p["domain"]["boundary"].size(), 2 * boundary_cycle(s.hyperbolic()->domain).size());
  EXPECT_EQ(p["tiles"].size(), s.hyperbolic()->cover.tiles.size());
}

TEST(RenderViewerPage, WrittenByStructureOutputsUnlessTurnedOff) {
  const SurfaceStructure& s = genus_two().structure;
  ASSERT_TRUE(s.ok());
  const std::filesystem::path on = test::temp_dir("viewer_on"), off = test::temp_dir("viewer_off");
  render::StructureOutputOptions options;
  options.figures = false;
  const std::vector<std::string> files = render::write_structure_outputs(s, on, options);
  EXPECT_EQ(std::count(files.begin(), files.end(), "viewer.html"), 1);
  EXPECT_TRUE(std::filesystem::exists(on / "viewer.html"));
  const nlohmann::json p = payload_of(test::slurp(on / "viewer.html"));
  EXPECT_EQ(p["files"].back(), "structure.json");
  EXPECT_TRUE(p["summary"]["relation_residual"].is_number());  // structure.json's headline numbers
  options.viewer = false;
  const std::vector<std::string> without = render::write_structure_outputs(s, off, options);
  EXPECT_EQ(std::count(without.begin(), without.end(), "viewer.html"), 0);
  EXPECT_FALSE(std::filesystem::exists(off / "viewer.html"));
}

// An intrinsic metric has no positions: the page has no 3D view and carries no surface arrays,
// the disk and the group as with positions.
TEST(RenderViewerPage, WithoutPositionsThePageHasTheDiskOnly) {
  const PolygonSoup soup = test::genus_soup(2, 2000);
  const Surface surface = build_surface(soup);
  StructureOptions options;
  options.metric_source = MetricSource::Lengths;
  const SurfaceStructure s =
      surface_structure(surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions), options);
  ASSERT_TRUE(s.ok()) << s.reason;
  const nlohmann::json p = payload_of(render::viewer_page(s));
  EXPECT_FALSE(p["surface"]["has_positions"].get<bool>());
  EXPECT_TRUE(p["surface"]["faces"].empty());
  EXPECT_TRUE(p["loops"].empty());
  EXPECT_EQ(p["tiles"].size(), s.hyperbolic()->cover.tiles.size());
}

// Genus 0: the sphere's faces with their charts, and with the input's positions the area
// distortion per face (log of the image's share of the sphere over the input face's share).
TEST(RenderViewerPage, TheSphereWithItsChartsAndDistortion) {
  SurfaceOptions generate;
  generate.kind = SurfaceKind::Sphere;
  generate.target_faces = 1000;
  const Surface surface = build_surface(generate_surface(generate));
  const SurfaceStructure s = surface_structure(
      surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions), {}, surface.positions);
  ASSERT_TRUE(s.ok()) << s.reason;
  render::ViewerOptions options;
  nlohmann::json p = payload_of(render::viewer_page(s, options));
  EXPECT_EQ(p["geometry"], "spherical");
  const std::size_t faces = p["sphere"]["faces"].size() / 3;
  EXPECT_EQ(p["sphere"]["chart"].size(), faces);
  EXPECT_EQ(p["sphere"]["charts"].size(), 6u);
  EXPECT_TRUE(p["sphere"]["distortion"].is_null());  // no input positions given
  options.input_positions = surface.positions;
  p = payload_of(render::viewer_page(s, options));
  ASSERT_EQ(p["sphere"]["distortion"].size(), faces);
  // A round sphere's map is close to an isometry: the shares agree to a few per cent.
  for (const auto& d : p["sphere"]["distortion"]) EXPECT_LT(std::abs(d.get<double>()), 0.2);
}

}  // namespace
}  // namespace erlangen
