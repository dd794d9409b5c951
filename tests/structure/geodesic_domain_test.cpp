// The geodesic 4g-gon: Gauss-Bonnet area and the side pairing of its corners.
#include "erlangen/structure/geodesic_domain.hpp"

#include "structure_pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

TEST(GeodesicDomain, AreaIsGaussBonnetAndSidesPair) {
  for (int genus : {2, 3}) {
    SCOPED_TRACE("genus " + std::to_string(genus));
    const test::Pipeline p = test::run_pipeline(genus, genus == 2 ? 20000 : 6000);
    const GeodesicDomain g = geodesic_domain(p.domain, p.layout, p.group);
    ASSERT_EQ(g.corners.size(), std::size_t(4 * genus));
    double sum = 0;
    for (double angle : g.interior_angles) {
      EXPECT_GT(angle, 0.0);
      EXPECT_LT(angle, 2 * std::numbers::pi);
      sum += angle;
    }
    // The corners are the 4g lifts of one point: their angles close up to a full turn, so the
    // area (4g - 2)π - Σ angles is 4π(g - 1), the surface's area. The layout's error at the
    // corners (~1e-10 at genus 2, 20k faces; larger on coarser meshes) bounds how well.
    const double tolerance = genus == 2 ? 1e-9 : 1e-6;
    EXPECT_NEAR(sum, 2 * std::numbers::pi, tolerance * 2 * std::numbers::pi);
    EXPECT_NEAR(g.area, 4 * std::numbers::pi * (genus - 1), tolerance * 4 * std::numbers::pi * (genus - 1));
    EXPECT_NEAR(g.area, p.metric.flow.total_area, tolerance * g.area);
    EXPECT_LT(g.max_side_mismatch, genus == 2 ? 1e-9 : 1e-6);
  }
}

}  // namespace
}  // namespace erlangen
