// Words in the generators (structure/group_word.hpp) on the built-in genus-2 surface's group:
// reduction, inverses, products and their matrices in the paper's order, the side-map words.
#include "erlangen/structure/group_word.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {
namespace {

double max_abs(const QuadFrame& m) {
  double x = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) x = std::max(x, std::abs(double(m(i, j))));
  return x;
}

TEST(GroupWord, ReducesInvertsAndRoundTrips) {
  const test::StructureRun& p = test::shared_genus_two();
  EXPECT_EQ(reduced({1, 2, -2, -1, 3}), GroupWord({3}));
  EXPECT_EQ(inverse(GroupWord{1, -2, 3}), GroupWord({-3, 2, -1}));
  EXPECT_EQ(word_string(p.group(), {1, -4}), "a1 b2^-1");
  EXPECT_EQ(parse_word(p.group(), "a1 b2^-1"), GroupWord({1, -4}));
  EXPECT_EQ(word_string(p.group(), {}), "1");
  EXPECT_THROW(parse_word(p.group(), "c1"), std::invalid_argument);
  // The paper's convention: in "a1 b1" a1 acts first.
  const Eigen::Matrix3d ab = word_matrix(p.group(), {1, 2});
  EXPECT_LT((ab - p.group().generators[1] * p.group().generators[0]).cwiseAbs().maxCoeff(),
            1e-9 * ab.cwiseAbs().maxCoeff());
  // The canonical relation as a word is the identity.
  const Eigen::Matrix3d relator = word_matrix(p.group(), {1, 2, -1, -2, 3, 4, -3, -4});
  EXPECT_LT(hyperbolic_distance(relator * HyperboloidPoint(0, 0, 1), HyperboloidPoint(0, 0, 1)), 1e-8);
}

TEST(GroupWord, SideMapWordsAgreeWithTheLayout) {
  const test::StructureRun& p = test::shared_genus_two();
  const std::size_t n = p.domain().sides.size();
  for (std::size_t k = 0; k < n; ++k) {
    // The word's matrix moves the partner side's vertices onto this side's like the side map does.
    const Eigen::Matrix3d t = word_matrix(p.group(), side_map_word(p.domain(), p.group(), int(k)));
    const DomainSide& side = p.domain().sides[k];
    const DomainSide& partner = p.domain().sides[std::size_t(side.partner)];
    double worst = 0;
    for (std::size_t i = 0; i < side.halfedges.size(); ++i) {
      const Index v = p.domain().disk.tail(side.halfedges[i]);
      const Index w = p.domain().disk.head(partner.halfedges[partner.halfedges.size() - 1 - i]);
      worst = std::max(worst, hyperbolic_distance(t * p.layout().hyperboloid[std::size_t(w)],
                                                  p.layout().hyperboloid[std::size_t(v)]));
    }
    EXPECT_LT(worst, 1e-9) << side.label;
  }
}

// product() concatenates in order and reduces; its matrix is the later part's after the earlier
// part's, and the inverse word gives the inverse matrix (to the generators' distance from the
// Lorentz group, ~1e-16, which lorentz_inverse does not correct).
TEST(GroupWord, ProductsComposeInTheWordOrder) {
  const FuchsianGroup& group = test::shared_genus_two().group();
  const GroupWord u{1, -2}, v{2, 3};
  EXPECT_EQ(product({u, v}), GroupWord({1, 3}));
  EXPECT_EQ(product({u, inverse(u)}), GroupWord{});
  const QuadFrame uv = quad_word_matrix(group, product({u, v}));
  const QuadFrame vu = quad_word_matrix(group, v) * quad_word_matrix(group, u);
  EXPECT_LT(max_abs(uv - vu), 1e-13 * max_abs(uv));
  const QuadFrame reversed_order = quad_word_matrix(group, u) * quad_word_matrix(group, v);
  EXPECT_GT(max_abs(uv - reversed_order), 1e-3 * max_abs(uv));
  const QuadFrame one = quad_word_matrix(group, u) * quad_word_matrix(group, inverse(u));
  EXPECT_LT(max_abs(one - QuadFrame::Identity()), 1e-13 * max_abs(uv));
}

}  // namespace
}  // namespace erlangen
