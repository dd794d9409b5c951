#include "erlangen/generate/protrusion.hpp"

#include "erlangen/flow/uniformization.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

PolygonSoup sphere_soup(long faces) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Sphere;
  options.target_faces = faces;
  return generate_surface(options);
}

TEST(Protrusion, KeepsTheGenusAndGrowsALongTube) {
  const PolygonSoup base = test::genus_soup(2, 1000);
  const PolygonSoup tube = with_protrusion(base, 0, 40);
  const Surface s = build_surface(tube);
  EXPECT_EQ(s.mesh.euler_characteristic(), -2);
  EXPECT_EQ(s.mesh.boundary_loop_count(), 0);
  EXPECT_GT(tube.triangles.size(), base.triangles.size() + 200);  // ~40 rings of 2 x 6 faces
  double far = 0;
  for (const Vec3& p : tube.positions) far = std::max(far, (p - base.positions[0]).norm());
  EXPECT_GT(far, 1.0);  // the built-in surface's edges are ~0.1 long: the tube reaches far out
  EXPECT_THROW(with_protrusion(base, Index(base.positions.size()), 20), std::invalid_argument);
}

// Long protrusions make the conformal factor span e^(length/radius); the default scheme has a
// solution on every closed surface and must find it (no "no_solution").
TEST(Protrusion, TheDefaultFlowConvergesOnLongTubes) {
  for (const bool hyperbolic : {true, false}) {
    const PolygonSoup base = hyperbolic ? test::genus_soup(2, 1000) : sphere_soup(1000);
    for (const double ratio : {20.0, 40.0, 80.0}) {
      const Surface s = build_surface(with_protrusion(base, 0, ratio));
      const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
      if (!hyperbolic) {
        // Genus 0: the map to the sphere (its flow on the punctured sphere, quad where the
        // double layout misses).
        const SurfaceStructure st = surface_structure(s.mesh, lengths, {}, s.positions);
        ASSERT_TRUE(st.ok()) << ratio << ": " << st.reason;
        EXPECT_EQ(st.spherical()->map.inverted_faces, 0) << ratio;
        EXPECT_LT(st.spherical()->atlas.max_transition_residual, 1e-9) << ratio;
        continue;
      }
      const Uniformization u = uniformize(s.mesh, lengths);
      EXPECT_TRUE(u.flow.converged()) << ratio << ": " << u.flow.reason;
      double u_min = 0, u_max = 0;
      for (Index v = 0; v < s.mesh.vertex_count(); ++v)
        u_min = std::min(u_min, u.flow.u[v]), u_max = std::max(u_max, u.flow.u[v]);
      std::printf("genus 2 + tube %g: %d iterations, max |K| %.3g, u in [%.1f, %.1f]\n", ratio, u.flow.iterations,
                  u.flow.max_curvature_error, u_min, u_max);
      EXPECT_NEAR(u.flow.total_area, 4 * std::numbers::pi, 1e-8);
      EXPECT_LT(u_min, -0.9 * ratio);  // the tube's far end: ~e^-ratio
      // The structure: the group is exact at every length; the atlas's charts hold the tube in
      // double coordinates about their origins, which resolve its faces up to ~e^-36 of the
      // domain's size. Beyond, the result says so (issue 20: charts centred on the tube).
      const SurfaceStructure st = surface_structure(s.mesh, lengths, {}, s.positions);
      ASSERT_NE(st.hyperbolic(), nullptr) << st.reason;
      EXPECT_LT(st.hyperbolic()->group.relation_residual, 1e-9) << ratio;
      if (ratio < 30) {
        EXPECT_TRUE(st.ok()) << ratio << ": " << st.reason;
      } else {
        EXPECT_EQ(st.status, Status::PrecisionLost) << ratio;
        EXPECT_NE(st.reason.find("scale factors span e^"), std::string::npos) << st.reason;
      }
    }
  }
}

// The schemes without guaranteed existence are judged by whether their flow stalls, not by how far
// the scale factors spread: on a tube 40 times as long as wide both converge, to factors of e^-38.
TEST(Protrusion, SchemesWithoutGuaranteedExistenceAreNotStoppedForTheirSpan) {
  const Surface s = build_surface(with_protrusion(test::genus_soup(2, 1000), 0, 40));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  for (const ConformalScheme scheme : {ConformalScheme::CirclePacking, ConformalScheme::VertexScalingFixed}) {
    UniformizationOptions options;
    options.scheme = scheme;
    const Uniformization u = uniformize(s.mesh, lengths, options);
    ASSERT_TRUE(u.flow.converged()) << conformal_scheme_name(scheme) << ": " << u.flow.reason;
    EXPECT_LT(*std::min_element(u.flow.u.begin(), u.flow.u.end()), -30) << conformal_scheme_name(scheme);
  }
}

}  // namespace
}  // namespace erlangen
