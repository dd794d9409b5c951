// `erlangen structure` on the shared real meshes of genus 0 and 1, and the disks whose double is
// a sphere (issue 6, item 5): the targets of the spherical and flat structures on each.
#include "../test_support.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

struct SharedSurface {
  const char* file;
  int genus;  // of the closed surface structure runs on (the double for a disk)
  // Genus 1: the relative gap allowed between the layout's tau (vertex scaling's discrete
  // conformal class) and the holomorphic form's (cotangent harmonic forms). Both converge to the
  // smooth modulus at O(h^2) but from different discretizations, so the gap is the mesh's
  // resolution, not rounding: measured 2.9e-4 (kitten.obj) to 5.3e-3 (torus_knot.obj, 2880 faces
  // round a thin knotted tube), so 1e-2 leaves a factor 1.9 over the coarsest.
  double tau_gap = 1e-2;
};

nlohmann::json run_structure(const SharedSurface& m, fs::path& out) {
  out = test::temp_dir(std::string("structure_shared01_") + m.file) / "out";
  const auto r = test::run_cli(
      {"structure", (test::shared_mesh_dir() / m.file).string(), "-o", out.string(), "--layers", "1", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "structure.json");
  return nlohmann::json::parse(in);
}

// Signed area of the spherical triangle abc on the unit sphere (Van Oosterom and Strackee).
double spherical_triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

void expect_spherical_targets(const nlohmann::json& j, const fs::path& out) {
  EXPECT_EQ(j["geometry"], "spherical");
  EXPECT_EQ(j["topology"]["genus"], 0);
  const nlohmann::json& c = j["conformal_map"];
  // Möbius-normalized: MobiusCenteringOptions' tolerance, relative to the unit radius.
  EXPECT_LE(c["centroid_norm"].get<double>(), 1e-12);
  EXPECT_EQ(c["inverted_faces"], 0);
  const double mean = c["angle_error"]["mean"].get<double>(), rms = c["angle_error"]["rms"].get<double>(),
               max = c["angle_error"]["max"].get<double>();
  EXPECT_TRUE(std::isfinite(mean) && std::isfinite(rms) && std::isfinite(max));
  EXPECT_LE(mean, rms);
  EXPECT_LE(rms, max);
  EXPECT_LT(max, std::numbers::pi);
  // The compared edges' image lengths are e^((u_i + u_j) / 2) l_ij up to the development's
  // relative edge error, which the when-needed rule keeps to 1e-10 in double (else the quad path,
  // ~1e-20); a log cross ratio sums four log lengths, so it is off by at most 4x that, plus the
  // flow's own residual (max |K| ~1e-14 after the polish step; 1.7e-14 observed on cow in quad).
  const double layout = c["max_layout_edge_error"].get<double>();
  EXPECT_LE(layout, 1e-10);
  EXPECT_GT(c["cross_ratio_edges"].get<long long>(), 0);
  EXPECT_LE(c["max_log_cross_ratio_error"].get<double>(), 4 * layout + 1e-12);
  EXPECT_EQ(j["atlas"]["kind"], "projective_cube");
  EXPECT_LE(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
  // Degree one: the signed spherical areas of the input's faces as written (drawn straight, folds
  // counted negatively) add up to 4 pi.
  const PolygonSoup sphere = read_mesh((out / "sphere.obj").string());
  double area = 0, radius_error = 0;
  for (const Vec3& x : sphere.positions) radius_error = std::max(radius_error, std::abs(x.norm() - 1));
  for (const Triangle& t : sphere.triangles)
    area += spherical_triangle_area(sphere.positions[t[0]], sphere.positions[t[1]], sphere.positions[t[2]]);
  EXPECT_LT(radius_error, 1e-14);
  EXPECT_NEAR(area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  if (j["topology"]["doubled"].get<bool>()) {
    // A disk's double: its boundary is a great circle, the map mirror-symmetric across it, and the
    // original half on one side.
    const nlohmann::json& d = j["double"];
    ASSERT_EQ(d["boundary_curves"].size(), 1u);
    const nlohmann::json& curve = d["boundary_curves"][0];
    EXPECT_LT(curve["max_distance_from_great_circle"].get<double>(), 1e-9);
    EXPECT_LT(curve["max_mirror_symmetry_error"].get<double>(), 1e-9);
    EXPECT_EQ(curve["original_faces_on_normal_side"], d["original_faces"]);
  }
}

std::complex<double> as_complex(const nlohmann::json& x) { return {x[0].get<double>(), x[1].get<double>()}; }

void expect_flat_targets(const nlohmann::json& j, const SharedSurface& m) {
  EXPECT_EQ(j["geometry"], "euclidean");
  EXPECT_EQ(j["topology"]["genus"], 1);
  const nlohmann::json& lattice = j["lattice"];
  const std::complex<double> tau = as_complex(lattice["tau"]), form = as_complex(lattice["tau_holomorphic_form"]);
  // The standard fundamental domain, both methods.
  for (const std::complex<double> t : {tau, form}) {
    EXPECT_GT(t.imag(), 0) << t;
    EXPECT_LE(std::abs(t.real()), 0.5 + 1e-12) << t;
    EXPECT_GE(std::abs(t), 1 - 1e-12) << t;
  }
  EXPECT_LT(std::abs(tau - form) / std::abs(form), m.tau_gap) << tau << " " << form;
  // The periods: the reduced pair gives tau, the given pair its unreduced value, and their
  // covolume is the flat metric's area.
  const std::complex<double> w1 = as_complex(lattice["periods"][0]), w2 = as_complex(lattice["periods"][1]);
  const std::complex<double> r1 = as_complex(lattice["reduced_periods"][0]),
                             r2 = as_complex(lattice["reduced_periods"][1]);
  EXPECT_LT(std::abs(r2 / r1 - tau) / std::abs(tau), 1e-12);
  EXPECT_LT(std::abs(w2 / w1 - as_complex(lattice["tau_unreduced"])) / std::abs(w2 / w1), 1e-12);
  const double covolume = std::abs((std::conj(w1) * w2).imag()),
               reduced_covolume = std::abs((std::conj(r1) * r2).imag());
  EXPECT_NEAR(reduced_covolume / covolume, 1, 1e-12);  // an SL(2, Z) change of basis
  EXPECT_NEAR(covolume / j["layout"]["domain_area"].get<double>(), 1, 1e-9);
  EXPECT_LT(lattice["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_LT(lattice["max_rotation_error"].get<double>(), 1e-9);
  const nlohmann::json& atlas = j["atlas"];
  EXPECT_EQ(atlas["kind"], "affine");
  EXPECT_EQ(atlas["uncovered_faces"], 0);
  EXPECT_EQ(atlas["folded_faces"], 0);
  EXPECT_LE(atlas["max_transition_residual"].get<double>(), 1e-9);
}

class StructureOnSharedGenusZeroAndOne : public ::testing::TestWithParam<SharedSurface> {};

TEST_P(StructureOnSharedGenusZeroAndOne, MeetTheTargets) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const SharedSurface m = GetParam();
  fs::path out;
  const nlohmann::json j = run_structure(m, out);
  if (m.genus == 0) expect_spherical_targets(j, out);
  else expect_flat_targets(j, m);
}

// Every shared closed mesh of genus 0 and 1, and every disk (its double is a sphere); measured
// user CPU seconds of the whole run (release, --layers 1, -q) in BENCHMARKS.md (genus 0 and 1 on
// the shared meshes; the six largest in "Every shared mesh in the structure tests": igea.off, 269k
// faces, 21.7 s user loaded, the slowest here). dancer.off has no solution on its fixed
// triangulation (the default) and is run with flips by
// StructureFlat.SharedDancerRunsOnTheCommonRefinement.
INSTANTIATE_TEST_SUITE_P(
    GenusZeroAndOne, StructureOnSharedGenusZeroAndOne,
    ::testing::Values(SharedSurface{"cow.off", 0}, SharedSurface{"cheburashka.off", 0}, SharedSurface{"spot.obj", 0},
                      SharedSurface{"max_planck.off", 0}, SharedSurface{"bunny_closed.obj", 0},
                      SharedSurface{"gargoyle.obj", 0}, SharedSurface{"falcon_statue.obj", 0},
                      SharedSurface{"armadillo.obj", 0}, SharedSurface{"lion_head.off", 0},
                      SharedSurface{"camel_head.off", 0}, SharedSurface{"cow_head.obj", 0},
                      SharedSurface{"demosthenes.obj", 0}, SharedSurface{"face.obj", 0}, SharedSurface{"mask.off", 0},
                      SharedSurface{"igea.off", 0}, SharedSurface{"nefertiti.obj", 0}, SharedSurface{"horse.ply", 0},
                      SharedSurface{"venus.off", 0}, SharedSurface{"torus.obj", 1}, SharedSurface{"torus_knot.obj", 1},
                      SharedSurface{"bob.obj", 1}, SharedSurface{"kitten_20k.off", 1},
                      SharedSurface{"rocker_arm.off", 1}, SharedSurface{"hand.off", 1}, SharedSurface{"kitten.obj", 1}),
    [](const ::testing::TestParamInfo<SharedSurface>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
      return name;
    });

}  // namespace
}  // namespace erlangen
