// The universal cover's tiles (structure/universal_cover.hpp): every reduced word up to a length
// once, the relation's coincidences merged, neighbouring tiles sharing their sides to the side
// maps' accuracy, on a near domain (built-in genus 2), a far one (built-in genus 5, reach ~19,
// where the double Lorentz matrices' tiles fell apart) and through the word group's placement.
#include "erlangen/structure/universal_cover.hpp"

#include "erlangen/flow/quad_polish.hpp"
#include "erlangen/structure/word_group.hpp"

#include "erlangen/topology/refined_metric.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace erlangen {
namespace {

std::vector<int> tiles_per_layer(const UniversalCover& cover, int layers) {
  std::vector<int> count(std::size_t(layers + 1), 0);
  for (const CoverTile& t : cover.tiles) ++count[std::size_t(t.layer)];
  return count;
}

// Poincaré disk distance between two copies of a glued vertex is at most half their hyperbolic
// distance (the metric is 2 |dz| / (1 - |z|^2)), which the side maps keep to max_side_mismatch;
// the cover reads the partner's vertex from the next side halfedge's frame rather than from the
// glued halfedge's head, a difference of the layout's edge error, hence the slack of 2.
double shared_side_bound(const FuchsianGroup& group) { return group.max_side_mismatch + 1e-12; }

// In a surface group with the one relator of length 4g, a reduced word of length <= 4g is
// trivial only as a cyclic conjugate of the relator or its inverse (small cancellation): at
// genus 2 every reduced word up to length 3 is its own element, and among the 8 * 7^3 of length
// 4 exactly 8 pairs coincide (the relator's 16 cyclic words, each pair met twice).
TEST(UniversalCover, GenusTwoCountsEveryReducedWordOnceAndNeighboursShareSides) {
  const test::StructureRun& p = test::shared_genus_two();
  ASSERT_EQ(p.group().generators.size(), 4u);
  const UniversalCover cover = universal_cover(p.domain(), p.layout(), p.group(), nullptr, {4, 0.0});
  EXPECT_EQ(cover.placement, "layout");
  EXPECT_EQ(tiles_per_layer(cover, 4), (std::vector<int>{1, 8, 56, 392, 8 * 7 * 7 * 7 - 8}));
  EXPECT_GT(cover.shared_sides, 3000);
  // Each tile's word is its element in group_word.hpp's convention (the first letter acts first);
  // read the other way round most words of two or more letters are another element.
  auto relative_difference = [](const QuadFrame& a, const QuadFrame& b) {
    double difference = 0, size = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        difference = std::max(difference, std::abs(double(a(i, j) - b(i, j)))),
        size = std::max(size, std::abs(double(b(i, j))));
    return difference / size;
  };
  double word_mismatch = 0;
  int other_way_round = 0;
  for (const CoverTile& t : cover.tiles) {
    const QuadFrame element = lorentz_from_su11(t.element);
    word_mismatch = std::max(word_mismatch, relative_difference(quad_word_matrix(p.group(), t.word), element));
    const GroupWord backwards(t.word.rbegin(), t.word.rend());
    if (relative_difference(quad_word_matrix(p.group(), backwards), element) > 1e-6) ++other_way_round;
  }
  EXPECT_LT(word_mismatch, 1e-13);
  EXPECT_GT(other_way_round, int(cover.tiles.size()) / 2);
  EXPECT_LE(cover.max_shared_side_mismatch, shared_side_bound(p.group()));
  // Every corner of every tile is a lift of the base point: the 4g corners of a tile meet the
  // neighbours' corners, so the cover's corner positions are where its boundary's side starts are.
  ASSERT_EQ(cover.corners.size(), 8u);
  EXPECT_EQ(cover.corners[0], 0u);
  // The default pruning (drawn size 0.01) keeps the 8 neighbours and part of the second ring.
  const UniversalCover drawn = universal_cover(p.domain(), p.layout(), p.group(), nullptr, {});
  const std::vector<int> per_layer = tiles_per_layer(drawn, 3);
  EXPECT_EQ(per_layer[1], 8);
  EXPECT_LE(drawn.max_shared_side_mismatch, shared_side_bound(p.group()));
  std::printf(
      "genus 2: %zu tiles at layers 4 (min size 0), shared sides %.3g (group sides %.3g), %.3f s; "
      "default: %zu tiles (%d, %d, %d, %d), %.3f s\n",
      cover.tiles.size(), cover.max_shared_side_mismatch, p.group().max_side_mismatch, cover.seconds,
      drawn.tiles.size(), per_layer[0], per_layer[1], per_layer[2], per_layer[3], drawn.seconds);
}

// Genus 5 at 2000 faces: the domain reaches ~19 from its centre and the generators move it by
// up to ~2 x 19. The tiles' vertices as (element . frame) in quad SU(1,1) share sides to the
// group's accuracy; the double Lorentz product (map * hyperboloid point) the cover drew before
// loses ~eps e^(2 x 19) there (printed).
TEST(UniversalCover, FarGenusFiveDomainsNeighboursShareSides) {
  const test::StructureRun p = test::structure_run(5, 2000);
  ASSERT_EQ(p.group().generators.size(), 10u);
  double reach = 0;
  for (const HyperboloidPoint& x : p.layout().hyperboloid) reach = std::max(reach, std::acosh(x.z()));
  EXPECT_GT(reach, 12.0);
  const UniversalCover cover = universal_cover(p.domain(), p.layout(), p.group(), nullptr, {1, 0.0});
  ASSERT_EQ(tiles_per_layer(cover, 1), (std::vector<int>{1, 20}));
  EXPECT_LE(cover.max_shared_side_mismatch, shared_side_bound(p.group()));
  // The pruned cover keeps exactly the neighbours whose boundary's bounding box reaches 0.01.
  const UniversalCover drawn = universal_cover(p.domain(), p.layout(), p.group(), nullptr, {1, 0.01});
  std::vector<GroupWord> large;
  for (const CoverTile& t : cover.tiles) {
    double x0 = 2, x1 = -2, y0 = 2, y1 = -2;
    for (const std::complex<double>& z : t.boundary)
      x0 = std::min(x0, z.real()), x1 = std::max(x1, z.real()), y0 = std::min(y0, z.imag()),
      y1 = std::max(y1, z.imag());
    if (t.layer == 0 || std::max(x1 - x0, y1 - y0) >= 0.01) large.push_back(t.word);
  }
  std::vector<GroupWord> kept;
  for (const CoverTile& t : drawn.tiles) kept.push_back(t.word);
  EXPECT_EQ(kept, large);
  EXPECT_GT(kept.size(), 1u);
  // The same tiles from the double Lorentz matrices, as drawn before.
  const std::vector<Index> cycle = boundary_cycle(p.domain());
  double double_offset = 0;
  for (const CoverTile& t : cover.tiles)
    for (std::size_t i = 0; i < cycle.size(); ++i)
      double_offset = std::max(
          double_offset,
          std::abs(hyperboloid_to_poincare(t.map * p.layout().hyperboloid[std::size_t(cycle[i])]) - t.boundary[i]));
  std::printf(
      "genus 5: reach %.1f, %zu neighbours (%zu drawn at 0.01), shared sides %.3g (group sides %.3g), "
      "double matrices' tiles off by %.3g, %.3f s\n",
      reach, cover.tiles.size() - 1, drawn.tiles.size() - 1, cover.max_shared_side_mismatch,
      p.group().max_side_mismatch, double_offset, cover.seconds);
}

// Through the word group (forced on a genus 3 whose direct layout also works): the tiles placed
// from its factored per-face elements, the domain's own tile where its canonical layout is.
TEST(UniversalCover, WordPlacementsTilesShareSides) {
  const test::StructureRun p = test::structure_run(3, 4000);
  const QuadPolishedMetric polished = polish_hyperbolic_metric(p.surface.mesh, p.metric().mesh_lengths);
  ASSERT_TRUE(polished.converged) << polished.reason;
  const EdgeData<Quad> refined = refined_hyperbolic_lengths(p.basis().refined, p.surface.mesh, polished.lengths);
  const WordGroup words = word_group(p.basis().refined.mesh, refined, p.domain());
  ASSERT_TRUE(words.ok) << words.reason;
  const UniversalCover cover =
      universal_cover(p.domain(), words.canonical_layout, words.group, &words.placement, {2, 0.0});
  EXPECT_EQ(cover.placement, "words");
  EXPECT_EQ(tiles_per_layer(cover, 2), (std::vector<int>{1, 12, 12 * 11}));
  EXPECT_LE(cover.max_shared_side_mismatch, shared_side_bound(words.group));
  double domain_offset = 0;
  const std::vector<Index> cycle = boundary_cycle(p.domain());
  ASSERT_EQ(cycle.size(), cover.tiles[0].boundary.size());
  for (std::size_t i = 0; i < cycle.size(); ++i)
    domain_offset = std::max(
        domain_offset, std::abs(cover.tiles[0].boundary[i] - words.canonical_layout.poincare[std::size_t(cycle[i])]));
  EXPECT_LT(domain_offset, 1e-12);
  std::printf(
      "words genus 3: %zu tiles at layers 2, shared sides %.3g (group sides %.3g), domain vs layout %.3g, %.3f s\n",
      cover.tiles.size(), cover.max_shared_side_mismatch, words.group.max_side_mismatch, domain_offset, cover.seconds);
}

}  // namespace
}  // namespace erlangen
