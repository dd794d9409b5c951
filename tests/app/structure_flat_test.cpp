// `erlangen structure` for genus 1: the built-in torus and the annulus through its double.
#include "../test_support.hpp"
#include "../test_meshes.hpp"

#include "erlangen/flow/quad_flat_metric.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/write_mesh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_structure(const std::string& name, const std::vector<std::string>& generate) {
  const fs::path dir = test::temp_dir(name);
  const fs::path mesh = dir / (name + ".obj");
  std::vector<std::string> args = {"generate"};
  args.insert(args.end(), generate.begin(), generate.end());
  for (const std::string& a : {std::string("-o"), mesh.string(), std::string("-q")}) args.push_back(a);
  EXPECT_EQ(test::run_cli(args).exit_code, 0);
  const auto r = test::run_cli({"structure", mesh.string(), "-o", (dir / "out").string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (const auto& f : j["files"]) EXPECT_TRUE(fs::exists(dir / "out" / f.get<std::string>())) << f;
  return j;
}

std::complex<double> as_complex(const nlohmann::json& x) { return {x[0].get<double>(), x[1].get<double>()}; }

TEST(StructureFlat, TorusOfRevolution) {
  const nlohmann::json j = run_structure("structure_flat_torus", {"torus", "--faces", "2000"});
  EXPECT_EQ(j["geometry"], "euclidean");
  EXPECT_EQ(j["topology"]["genus"], 1);
  EXPECT_EQ(j["fundamental_group"]["relation"], "a1 b1 a1^-1 b1^-1");
  // R = 1, r = 0.4: tau = i r / sqrt(R^2 - r^2), reduced by S to i sqrt(R^2 - r^2) / r.
  const std::complex<double> exact(0, std::sqrt(0.84) / 0.4);
  const std::complex<double> tau = as_complex(j["lattice"]["tau"]),
                             form = as_complex(j["lattice"]["tau_holomorphic_form"]);
  // Observed relative errors at 2000 faces: 3.6e-3 (layout), 1.6e-3 (holomorphic form).
  EXPECT_LT(std::abs(tau - exact) / std::abs(exact), 1e-2) << tau;
  EXPECT_LT(std::abs(form - exact) / std::abs(exact), 1e-2) << form;
  EXPECT_LE(std::abs(tau.real()), 0.5 + 1e-12);
  EXPECT_GE(std::abs(tau), 1 - 1e-12);
  // The reduced periods give the reduced tau.
  const auto& rp = j["lattice"]["reduced_periods"];
  EXPECT_NEAR(std::abs(as_complex(rp[1]) / as_complex(rp[0]) - tau), 0, 1e-12);
  EXPECT_LT(j["lattice"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_LT(j["lattice"]["max_rotation_error"].get<double>(), 1e-9);
  // The flat metric's area is the lattice's covolume.
  EXPECT_NEAR(j["layout"]["lattice_area"].get<double>() / j["layout"]["domain_area"].get<double>(), 1, 1e-9);
  EXPECT_EQ(j["atlas"]["kind"], "affine");
  EXPECT_EQ(j["atlas"]["uncovered_faces"], 0);
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
  for (const auto& tr : j["atlas"]["transitions"]) {
    EXPECT_EQ(tr["matrix"][0][0], 1.0);
    EXPECT_EQ(tr["matrix"][2], nlohmann::json({0.0, 0.0, 1.0}));
  }
  EXPECT_FALSE(j.contains("double"));
}

TEST(StructureFlat, QuadPrecisionAlwaysAgreesWithTheDoublePath) {
  // The built-in torus stays in double by default (its double lattice and atlas meet the targets);
  // --quad-precision always polishes the flat metric and lays the domain out in quad: the same
  // modulus to rounding, and a metric flat to quad's rounding.
  const fs::path dir = test::temp_dir("structure_flat_quad");
  const fs::path mesh = dir / "torus.obj";
  ASSERT_EQ(test::run_cli({"generate", "torus", "--faces", "1000", "-o", mesh.string(), "-q"}).exit_code, 0);
  nlohmann::json j[2];
  for (int quad = 0; quad < 2; ++quad) {
    const fs::path out = dir / (quad ? "quad" : "double");
    std::vector<std::string> args = {"structure", mesh.string(), "-o", out.string(), "-q"};
    if (quad) args.insert(args.end(), {"--quad-precision", "always"});
    const auto r = test::run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out / "structure.json");
    j[quad] = nlohmann::json::parse(in);
    EXPECT_EQ(j[quad]["atlas"]["uncovered_faces"], 0);
    EXPECT_EQ(j[quad]["atlas"]["folded_faces"], 0);
    EXPECT_LT(j[quad]["atlas"]["max_transition_residual"].get<double>(), 1e-12);
    EXPECT_LT(j[quad]["lattice"]["max_side_mismatch"].get<double>(), 1e-12);
  }
  const nlohmann::json &plain = j[0]["flow"]["quad_polish"], &polished = j[1]["flow"]["quad_polish"];
  EXPECT_FALSE(plain["used"].get<bool>());
  EXPECT_TRUE(plain["double_shortfall"].is_null());
  EXPECT_TRUE(polished["double_shortfall"].is_null());  // forced, not needed
  EXPECT_EQ(j[0]["layout"]["lengths_precision"], "double");
  // Observed 1.5e-13: the flow's max |K| 2.8e-15 times the domain's size over its shortest edges.
  EXPECT_LT(plain["double_layout_edge_error"].get<double>(), 1e-11);
  EXPECT_TRUE(polished["used"].get<bool>());
  EXPECT_EQ(j[1]["layout"]["lengths_precision"], "quad");
  // The polish stops once max |K| <= 1e-28 (QuadFlatMetricOptions::tolerance): one Newton step
  // from the flow's 2.7e-15 lands at 3.9e-30, quadratically; the branch that wrote this test saw
  // 9.2e-34 after two steps from a flow that still carried the 2 pi rounding bias.
  EXPECT_LE(polished["max_curvature"].get<double>(), QuadFlatMetricOptions{}.tolerance);
  EXPECT_GT(polished["steps"].get<int>(), 0);
  // The layout error is the residual curvature times the domain's size over its shortest edges,
  // ~50 here (double: 2.7e-15 -> 1.4e-13); observed 8.1e-29.
  EXPECT_LT(j[1]["layout"]["max_relative_edge_error"].get<double>(), 100 * QuadFlatMetricOptions{}.tolerance);
  EXPECT_LT(polished["max_correction"].get<double>(), 1e-12);  // the polish moves the flow's metric by its rounding
  const std::complex<double> tau = as_complex(j[0]["lattice"]["tau"]), quad_tau = as_complex(j[1]["lattice"]["tau"]);
  EXPECT_LT(std::abs(quad_tau - tau) / std::abs(tau), 1e-13) << tau << " " << quad_tau;  // observed 3.2e-15
  std::printf(
      "torus 1000 faces: double layout edge error %.3g; quad: max |K| %.3g -> %.3g in %d steps, layout %.3g, "
      "tau %.15f%+.15fi vs double %.15f%+.15fi (%.3g relative)\n",
      plain["double_layout_edge_error"].get<double>(), polished["initial_max_curvature"].get<double>(),
      polished["max_curvature"].get<double>(), polished["steps"].get<int>(),
      j[1]["layout"]["max_relative_edge_error"].get<double>(), quad_tau.real(), quad_tau.imag(), tau.real(), tau.imag(),
      std::abs(quad_tau - tau) / std::abs(tau));
}

TEST(StructureFlat, AnnulusThroughItsDouble) {
  // The annulus 0.4 <= |z| <= 1 is conformal to the cylinder [log 0.4, 0] x S^1 of height
  // log 2.5 and circumference 2 pi; its double is the torus with periods 2 pi and 2 i log 2.5,
  // tau = i log(2.5) / pi, reduced by S to i pi / log 2.5.
  const nlohmann::json j = run_structure("structure_flat_annulus", {"annulus", "--faces", "2000"});
  EXPECT_EQ(j["topology"]["doubled"], true);
  EXPECT_EQ(j["topology"]["genus"], 1);
  const std::complex<double> exact(0, std::numbers::pi / std::log(2.5));
  const std::complex<double> tau = as_complex(j["lattice"]["tau"]),
                             form = as_complex(j["lattice"]["tau_holomorphic_form"]);
  // Observed relative errors at 2000 faces: 2.8e-4 (layout), 1.1e-3 (holomorphic form).
  EXPECT_LT(std::abs(tau - exact) / std::abs(exact), 5e-3) << tau;
  EXPECT_LT(std::abs(form - exact) / std::abs(exact), 5e-3) << form;
  const auto& d = j["double"];
  EXPECT_EQ(d["original_faces"].get<long>() * 2, d["faces"].get<long>());
  EXPECT_EQ(d["original_faces"], j["topology"]["faces"]);
  ASSERT_EQ(d["boundary_curves"].size(), 2u);
  // Each boundary circle is a closed geodesic around the cylinder: its length is the period
  // 2 pi of the double, which is Im tau times the short period 2 log 2.5.
  const double short_period = std::abs(as_complex(j["lattice"]["reduced_periods"][0]));
  for (const auto& c : d["boundary_curves"]) {
    EXPECT_TRUE(c["closed"].get<bool>());
    EXPECT_LT(c["max_geodesic_curvature"].get<double>(), 1e-8);
    EXPECT_NEAR(c["length"].get<double>() / short_period, tau.imag(), 1e-9);
  }
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
  EXPECT_EQ(j["atlas"]["uncovered_faces"], 0);
}

TEST(StructureFlat, SliverTorusThroughFlipsAndStraightening) {
  // The torus of revolution with every 50th triangle split by a sliver at a degree-3 vertex
  // (inside the face: the same polyhedral surface). The flipping flow (2863 flips) is straightened
  // onto the input and tau is that of the smooth torus (observed relative error 2.4e-3; the plain
  // mesh's is 3.6e-3). Not with a sliver in every third triangle: then tau = 0.2007 + 2.2185i, and
  // 0.2014 + 2.2282i at four times the faces, a bias of vertex scaling's discrete conformal class
  // under regularly inserted vertices that refinement does not remove (the holomorphic form of
  // the same mesh gives 2.2917i), not of the straightening.
  const fs::path dir = test::temp_dir("structure_flat_slivers");
  const fs::path mesh = dir / "sliver_torus.obj";
  const PolygonSoup soup = test::with_slivers(test::grid_torus(40, 25), 50, 0.02);
  write_obj(mesh.string(), soup.positions, soup.triangles);
  const auto r =
      test::run_cli({"structure", mesh.string(), "-o", (dir / "out").string(), "--scheme", "vertex-scaling", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& st = j["flow"]["straightening"];
  ASSERT_TRUE(st.is_object());
  EXPECT_TRUE(st["valid"].get<bool>()) << st["reason"];
  EXPECT_GT(st["flips"].get<long long>(), 0);
  EXPECT_LT(st["max_curvature_error"].get<double>(), 1e-9);
  const std::complex<double> exact(0, std::sqrt(0.84) / 0.4);
  const std::complex<double> tau = as_complex(j["lattice"]["tau"]);
  EXPECT_LT(std::abs(tau - exact) / std::abs(exact), 1e-2) << tau;
  EXPECT_LT(j["lattice"]["max_side_mismatch"].get<double>(), 1e-9);
  std::printf("sliver torus: %lld flips, max |K| %.3g, tau %.6f%+.6fi (exact %.6fi, relative error %.3g)\n",
              st["flips"].get<long long>(), st["max_curvature_error"].get<double>(), tau.real(), tau.imag(),
              exact.imag(), std::abs(tau - exact) / std::abs(exact));
}

TEST(StructureFlat, SharedDancerRunsOnTheCommonRefinement) {
  // dancer.off: neither flow on the input's triangulation has a solution (circle packing's and
  // vertex-scaling-fixed's scale factors shrink to zero); the default flipping flow converges,
  // but straightening its edges folds input faces, so the flat structure runs on the common
  // refinement.
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const fs::path dir = test::temp_dir("structure_flat_dancer");
  const auto r = test::run_cli(
      {"structure", (test::shared_mesh_dir() / "dancer.off").string(), "-o", (dir / "out").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["flow"]["input_delaunay_flips"].get<long long>(), 0);
  EXPECT_EQ(j["flow"]["scheme"], "vertex-scaling");
  const nlohmann::json& st = j["flow"]["straightening"];
  ASSERT_TRUE(st.is_object());
  EXPECT_FALSE(st["valid"].get<bool>());
  EXPECT_GT(st["invalid_faces"].get<long long>(), 0);
  const nlohmann::json& cr = j["flow"]["common_refinement"];
  ASSERT_TRUE(cr.is_object());
  EXPECT_TRUE(cr["used"].get<bool>()) << cr["reason"];
  EXPECT_EQ(cr["vertices"].get<long long>() - cr["edges"].get<long long>() + cr["faces"].get<long long>(), 0);
  EXPECT_LT(cr["max_curvature_error"].get<double>(), 1e-10);
  const double area = j["flow"]["total_area"].get<double>();
  EXPECT_NEAR(cr["area"].get<double>(), area, 1e-11 * area);
  EXPECT_NEAR(j["layout"]["lattice_area"].get<double>(), area, 1e-9 * area);
  EXPECT_LT(j["lattice"]["max_side_mismatch"].get<double>(), 1e-20);  // observed 9.1e-31 (4.3e-13 in double)
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(),
            1e-9);  // 1.6e-16: of the coordinates rounded to double
  // dancer's flat metric has conformal factors down to e^-38 (the flipped triangulation's own
  // edges span 9.4e-18 to 2.7, the refinement's 1.4e-18 to 2.4), below what double-precision
  // positions resolve in a domain ~100 across: the double development misses edges (2.4e-2
  // observed) and its atlas misses faces, so the metric is polished and the domain laid out in
  // quad, and the atlas then covers every face.
  const nlohmann::json& polish = j["flow"]["quad_polish"];
  EXPECT_TRUE(polish["used"].get<bool>());
  // Why: the double atlas misses faces (1632 observed, each folded in its chart).
  ASSERT_TRUE(polish["double_shortfall"].is_string());
  EXPECT_NE(polish["double_shortfall"].get<std::string>().find("faces in no chart"), std::string::npos)
      << polish["double_shortfall"];
  EXPECT_GT(polish["double_layout_edge_error"].get<double>(), 1e-3);  // observed 2.4e-2
  EXPECT_LT(polish["max_curvature"].get<double>(), 1e-28);            // observed 1.3e-32, from 9.3e-14
  EXPECT_EQ(j["layout"]["lengths_precision"], "quad");
  EXPECT_LT(j["layout"]["max_relative_edge_error"].get<double>(),
            1e-15);  // observed 8.9e-20 (refinement slivers' heights)
  EXPECT_EQ(j["atlas"]["uncovered_faces"], 0);
  EXPECT_EQ(j["atlas"]["folded_faces"], 0);
  for (const auto& chart : j["atlas"]["charts"]) EXPECT_EQ(chart["folded_faces"], 0) << chart["name"];
  // The modulus of vertex scaling's discrete conformal class against the holomorphic form of
  // the input (a cotangent discretization): observed 2.0e-2 apart on this mesh, which neither
  // fixed-triangulation scheme can map; a wrong gluing of the refinement would break the sides.
  const std::complex<double> tau = as_complex(j["lattice"]["tau"]),
                             form = as_complex(j["lattice"]["tau_holomorphic_form"]);
  EXPECT_LT(std::abs(tau - form) / std::abs(form), 5e-2);
  std::printf(
      "dancer: %lld flips, %lld folded faces; refinement %lld faces (%lld crossings), max |K| %.3g; quad polish %.3g "
      "-> "
      "%.3g, layout %.3g; %lld uncovered faces; side mismatch %.3g, atlas %.3g, tau %.6f%+.6fi (holomorphic form "
      "%.6f%+.6fi)\n",
      st["flips"].get<long long>(), st["invalid_faces"].get<long long>(), cr["faces"].get<long long>(),
      cr["crossings"].get<long long>(), cr["max_curvature_error"].get<double>(),
      polish["initial_max_curvature"].get<double>(), polish["max_curvature"].get<double>(),
      j["layout"]["max_relative_edge_error"].get<double>(), j["atlas"]["uncovered_faces"].get<long long>(),
      j["lattice"]["max_side_mismatch"].get<double>(), j["atlas"]["max_transition_residual"].get<double>(), tau.real(),
      tau.imag(), form.real(), form.imag());
}

TEST(StructureFlat, LengthsGiveTheStructureOfThePositions) {
  // The torus's metric given intrinsically (--lengths) must give the same flat structure as the
  // run from positions, which no stage of the genus-1 pipeline reads beyond the lengths.
  const fs::path dir = test::temp_dir("structure_flat_lengths");
  const fs::path mesh = dir / "torus.obj";
  ASSERT_EQ(test::run_cli({"generate", "torus", "--faces", "2000", "-o", mesh.string(), "-q"}).exit_code, 0);
  test::write_lengths_of_mesh(mesh, dir / "lengths.txt");
  auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"structure", mesh.string(), "-o", (dir / name).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(dir / name / "structure.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json a = run("positions", {});
  const nlohmann::json b = run("lengths", {"--lengths", (dir / "lengths.txt").string()});
  EXPECT_EQ(b["flow"]["metric_source"], "lengths");
  for (const char* key : {"tau", "tau_holomorphic_form"}) {
    const std::complex<double> x = as_complex(a["lattice"][key]), y = as_complex(b["lattice"][key]);
    EXPECT_LT(std::abs(x - y) / std::abs(x), 1e-9) << key << " " << x << " " << y;  // observed: equal
  }
  EXPECT_LT(b["lattice"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_LT(b["atlas"]["max_transition_residual"].get<double>(), 1e-9);
}

TEST(StructureFlat, SkinnyTorusByDefaultIsVertexScalingNotThePoorlyFittedCirclePacking) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  // torus.obj (R = 1, r = 0.25, skinny triangles): the circle packing misses the input lengths by
  // up to 245% and its tau is 1.91i against the exact i sqrt(R^2 - r^2) / r = 3.873i. The default
  // scheme (vertex scaling with flips) is exactly discretely conformal to the surface; an explicit
  // --scheme circle-packing is kept, and its disagreement with the holomorphic form warned about.
  const fs::path dir = test::temp_dir("structure_flat_skinny_torus");
  const fs::path mesh = test::shared_mesh_dir() / "torus.obj";
  auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"structure", mesh.string(), "-o", (dir / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(dir / name / "structure.json");
    return std::pair{nlohmann::json::parse(in), r.err};
  };
  const std::complex<double> exact(0, std::sqrt(1 - 0.25 * 0.25) / 0.25);
  const auto [by_default, default_err] = run("default", {});
  EXPECT_EQ(by_default["flow"]["scheme"], "vertex-scaling");
  const double error = std::abs(as_complex(by_default["lattice"]["tau"]) - exact) / std::abs(exact);
  EXPECT_LT(error, 1e-3);
  EXPECT_LT(by_default["lattice"]["tau_difference"].get<double>() / std::abs(exact), 1e-3);
  std::printf("torus.obj: vertex scaling tau %.6f%+.6fi, relative error %.3g\n",
              as_complex(by_default["lattice"]["tau"]).real(), as_complex(by_default["lattice"]["tau"]).imag(), error);

  const auto [asked, asked_err] = run("circle_packing", {"--scheme", "circle-packing"});
  EXPECT_EQ(asked["flow"]["scheme"], "circle-packing");
  EXPECT_GT(std::abs(as_complex(asked["lattice"]["tau"]) - exact) / std::abs(exact), 0.3);  // the known failure
  EXPECT_NE(asked_err.find("differ by"), std::string::npos) << asked_err;
}

// One 1-to-4 midpoint subdivision: the same surface (each triangle split flat in its plane) on a
// finer mesh, keeping its non-Delaunay edges' shapes at every level.
PolygonSoup midpoint_subdivision(const PolygonSoup& coarse) {
  PolygonSoup fine;
  fine.positions = coarse.positions;
  std::map<std::pair<Index, Index>, Index> midpoint;
  auto mid = [&](Index a, Index b) {
    const auto key = std::minmax(a, b);
    auto [it, added] = midpoint.try_emplace(key, Index(fine.positions.size()));
    if (added) fine.positions.push_back(0.5 * (coarse.positions[a] + coarse.positions[b]));
    return it->second;
  };
  for (const Triangle& t : coarse.triangles) {
    const Index ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    fine.triangles.push_back({t[0], ab, ca});
    fine.triangles.push_back({ab, t[1], bc});
    fine.triangles.push_back({ca, bc, t[2]});
    fine.triangles.push_back({ab, bc, ca});
  }
  return fine;
}

TEST(StructureFlat, TorusKnotModulusConvergesUnderSubdivision) {
  // torus_knot.obj has 1295 edges that are not intrinsically Delaunay, and a midpoint subdivision
  // keeps them so. The flow runs in the surface's class (its intrinsic Delaunay triangulation's),
  // so tau approaches the holomorphic form's at O(h^2): |tau - tau_form| = 0.035 and 0.0092
  // observed at 2880 and 11520 faces (at 46080: 0.0023). In the input triangulation's own class,
  // as the flow ran before, it stayed near -0.372 + 7.1525i, 1e-2 from the form's at every level.
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const fs::path dir = test::temp_dir("structure_flat_torus_knot");
  const PolygonSoup coarse = read_mesh((test::shared_mesh_dir() / "torus_knot.obj").string());
  const PolygonSoup fine = midpoint_subdivision(coarse);
  write_obj((dir / "torus_knot_1.obj").string(), fine.positions, fine.triangles);
  double gap[2] = {0, 0};
  std::complex<double> tau[2];
  for (int level = 0; level < 2; ++level) {
    const fs::path mesh = level == 0 ? test::shared_mesh_dir() / "torus_knot.obj" : dir / "torus_knot_1.obj";
    const fs::path out = dir / ("out" + std::to_string(level));
    const auto r = test::run_cli({"structure", mesh.string(), "-o", out.string(), "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out / "structure.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["flow"]["scheme"], "vertex-scaling");
    EXPECT_GT(j["flow"]["input_delaunay_flips"].get<long long>(), 1000);
    tau[level] = as_complex(j["lattice"]["tau"]);
    gap[level] = std::abs(tau[level] - as_complex(j["lattice"]["tau_holomorphic_form"]));
    std::printf("level %d: %lld faces, tau %.6f%+.6fi, |tau - tau_form| %.3g\n", level,
                j["topology"]["faces"].get<long long>(), tau[level].real(), tau[level].imag(), gap[level]);
    std::fflush(stdout);  // before the next run's child process inherits the buffer
  }
  EXPECT_LT(gap[1], gap[0] / 3);  // O(h^2) would be / 4
  EXPECT_LT(gap[1], 0.012);
}

// viewer.html is written beside structure.json and listed in it; --no-viewer skips it.
TEST(StructureFlat, WritesTheViewerUnlessNoViewer) {
  const fs::path dir = test::temp_dir("cli_viewer");
  const fs::path mesh = dir / "torus.obj";
  ASSERT_EQ(test::run_cli({"generate", "torus", "--faces", "1000", "-o", mesh.string(), "-q"}).exit_code, 0);
  for (bool viewer : {true, false}) {
    const fs::path out = dir / (viewer ? "with" : "without");
    std::vector<std::string> args = {"structure", mesh.string(), "-o", out.string(), "-q"};
    if (!viewer) args.push_back("--no-viewer");
    const auto r = test::run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(fs::exists(out / "viewer.html"), viewer);
    std::ifstream in(out / "structure.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(std::count(j["files"].begin(), j["files"].end(), "viewer.html"), viewer ? 1 : 0);
  }
}

}  // namespace
}  // namespace erlangen
