// The geodesic 4g-gon: Gauss-Bonnet area and the side pairing of its corners.
#include "erlangen/structure/geodesic_domain.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

TEST(GeodesicDomain, AreaIsGaussBonnetAndSidesPair) {
  // Genus 2 only: on genus 3 the layout's side mismatch is ~1e-7 at 25k faces (see the note on
  // issue 5), which these 1e-9 checks would (rightly) fail.
  const test::StructureRun& p = test::shared_genus_two();
  const GeodesicDomain g = geodesic_domain(p.domain(), p.layout(), p.group());
  ASSERT_EQ(g.corners.size(), 8u);
  ASSERT_EQ(g.labels.front(), "a1");
  double sum = 0;
  for (double angle : g.interior_angles) {
    EXPECT_GT(angle, 0.0);
    EXPECT_LT(angle, 2 * std::numbers::pi);
    sum += angle;
  }
  // The corners are the 4g lifts of one point: their angles close up to a full turn, so the
  // area (4g - 2)π - Σ angles is 4π(g - 1), the surface's area (the flow's total area).
  EXPECT_NEAR(sum, 2 * std::numbers::pi, 1e-9 * 2 * std::numbers::pi);
  EXPECT_NEAR(g.area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  EXPECT_NEAR(g.area, p.metric().flow.total_area, 1e-9 * g.area);
  // Each side's generator carries its partner's endpoints onto its own.
  EXPECT_LT(g.max_side_mismatch, 1e-9);
}

}  // namespace
}  // namespace erlangen
