// The Fuchsian group of built-in genus 4 and 5 surfaces, whose fundamental domains reach 8-17
// from their centre: the layout then develops in quadruple precision (core/quad.hpp), and
// long double alone left side mismatches of 1e-4 (genus 4, 3k faces) to 1.7 (genus 5).
#include "erlangen/structure/atlas.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace erlangen {
namespace {

double reach(const HyperbolicLayout& layout) {
  double far = 0;
  for (const HyperboloidPoint& p : layout.hyperboloid) far = std::max(far, std::acosh(std::max(1.0, p.z())));
  return far;
}

// How far the generator is from SO+(2,1): |g^T J g - J| relative to |g|^2 (entries reach 1e9).
// Quadruple precision keeps it near 1e-30; long double frames would leave ~1e-19.
double lorentz_defect(const QuadFrame& g) {
  const QuadFrame J = QuadPoint(1, 1, -1).asDiagonal();
  const QuadFrame d = g.transpose() * J * g - J;
  long double worst = 0, size = 0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, std::abs(static_cast<long double>(d(i, k))));
      size = std::max(size, std::abs(static_cast<long double>(g(i, k))));
    }
  return double(worst / (size * size));
}

void expect_group_to_target(const test::StructureRun& p, int genus) {
  ASSERT_EQ(p.group().generators.size(), std::size_t(2 * genus));
  EXPECT_GT(reach(p.layout()), 6.0);  // beyond the long double layout's range: the quad path ran
  EXPECT_LT(p.group().max_side_mismatch, 1e-9);
  EXPECT_LT(p.group().relation_residual, 1e-9);
  EXPECT_GT(p.group().relation_residual, 0.0);  // a real number, not a cancellation to 0
  for (std::size_t g = 0; g < p.group().quad_generators.size(); ++g) {
    const Su11Lift lift = su11_lift(p.group().quad_generators[g]);
    EXPECT_GT(std::abs(lift.trace), 2.0) << p.group().names[g];  // hyperbolic
    EXPECT_LT(lorentz_defect(p.group().quad_generators[g]), 1e-24) << p.group().names[g];
    // |a|^2 - |b|^2 = 1, relative to |a|^2 (the rounding of a and b to double).
    EXPECT_NEAR((std::norm(lift.a) - std::norm(lift.b)) / std::norm(lift.a), 1 / std::norm(lift.a), 1e-14)
        << p.group().names[g];
  }
}

TEST(HighGenusGroup, GenusFourToTheTarget) {
  const test::StructureRun p = test::cli_generated_structure(4, 5000);
  expect_group_to_target(p, 4);
  const HyperbolicAtlas atlas = hyperbolic_atlas(p.domain(), p.layout(), p.group());
  EXPECT_TRUE(atlas.covers_every_face);
  EXPECT_LT(atlas.max_klein_transition_residual, 1e-9);
}

// The atlas's charts far from the layout's centre: the base-point chart's corners lie up to
// ~19 from it at genus 5. Before, placements and transitions were products of generators
// (entries ~e^(2 reach)), which cancel beyond quadruple precision for 4-5 letters, and the
// residuals were measured on double hyperboloid coordinates, which keep ~1e-16 e^(2d): 5e-7 to
// 3 (hyperbolic) and 2e-3 (Klein) on this mesh. Now charts are walked in local frames, centred on
// themselves, and checked in quadruple precision (atlas.cpp).
void expect_atlas_to_target(const test::StructureRun& p) {
  const HyperbolicAtlas atlas = hyperbolic_atlas(p.domain(), p.layout(), p.group());
  EXPECT_TRUE(atlas.covers_every_face);
  EXPECT_TRUE(atlas.all_injective);
  EXPECT_LT(atlas.max_transition_residual, 1e-9);
  EXPECT_LT(atlas.max_klein_transition_residual, 1e-9);
  EXPECT_GT(atlas.max_transition_residual, 0.0);
  double base_chart_extent = 0, largest_word = 0;
  for (const AtlasChart& c : atlas.charts) {
    EXPECT_LT(c.seam_mismatch, 1e-9) << c.name;
    if (c.name == "base point")
      for (const HyperboloidPoint& x : c.coordinates)
        base_chart_extent = std::max(base_chart_extent, std::acosh(std::max(1.0, x.z())));
  }
  // The base-point chart is centred on its own corner: its coordinates stay near the origin
  // (observed 3.8 at genus 5), not at the corner's ~19 from the layout's centre.
  EXPECT_LT(base_chart_extent, 6.0);
  for (const AtlasTransition& t : atlas.transitions) largest_word = std::max(largest_word, double(t.word.size()));
  EXPECT_GE(largest_word, 4.0);  // long words are among the transitions checked
}

TEST(HighGenusGroup, GenusFiveToTheTarget) {
  // 2000 faces: the domain reaches ~19 from its centre.
  const test::StructureRun p = test::cli_generated_structure(5, 2000);
  expect_group_to_target(p, 5);
  expect_atlas_to_target(p);
}

TEST(HighGenusGroup, GenusSixAtlasToTheTarget) {
  // 5000 faces: the domain reaches ~12 from its centre (at 3000 faces the basis' loops are twice
  // as long and it reaches 31, beyond what the layout holds; see docs/structure.md).
  const test::StructureRun p = test::cli_generated_structure(6, 5000);
  expect_group_to_target(p, 6);
  expect_atlas_to_target(p);
}

}  // namespace
}  // namespace erlangen
