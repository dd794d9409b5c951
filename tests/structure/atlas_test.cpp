// The hyperbolic and real projective atlases on the built-in genus-2 surface: coverage,
// injectivity, transitions checked on every shared vertex, and the words behind them.
#include "erlangen/structure/atlas.hpp"

#include "erlangen/hyperbolic/klein.hpp"
#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <set>

namespace erlangen {
namespace {

// Coarser meshes and genus >= 3 do not reach the 1e-9 side mismatch yet (see
// FuchsianGroup.SidesPairAndTheCanonicalRelationHolds).
const test::StructureRun& genus_two() { return test::shared_genus_two(); }

const HyperbolicAtlas& genus_two_atlas() {
  static const HyperbolicAtlas a = hyperbolic_atlas(genus_two().domain(), genus_two().layout(), genus_two().group());
  return a;
}

TEST(HyperbolicAtlas, ChartsCoverTheSurfaceInjectively) {
  const test::StructureRun& p = genus_two();
  const HyperbolicAtlas& atlas = genus_two_atlas();
  ASSERT_EQ(atlas.charts.size(), 6u);  // interior, 2g side pairs, base point
  EXPECT_EQ(atlas.charts.front().name, "interior");
  EXPECT_EQ(atlas.charts.back().name, "base point");
  std::vector<int> covered(std::size_t(p.basis().refined.mesh.face_count()), 0);
  for (const AtlasChart& c : atlas.charts) {
    SCOPED_TRACE(c.name);
    EXPECT_TRUE(c.injective);
    EXPECT_GT(c.min_signed_area, 0.0);
    EXPECT_LT(c.seam_mismatch, 1e-9);
    EXPECT_EQ(std::set<Index>(c.faces.begin(), c.faces.end()).size(), c.faces.size());
    for (Index f : c.faces) ++covered[std::size_t(f)];
    for (const HyperboloidPoint& x : c.coordinates) EXPECT_NEAR(-minkowski_dot(x, x), 1.0, 1e-9 * x.z() * x.z());
  }
  EXPECT_TRUE(atlas.covers_every_face);
  EXPECT_TRUE(atlas.all_injective);
  EXPECT_EQ(std::count(covered.begin(), covered.end(), 0), 0);
  // The base-point chart holds the whole star of the base vertex, its 4g sectors closing up round
  // it (the 4g copies of the base vertex get one position: seam_mismatch above), by 4g different
  // group elements.
  const AtlasChart& base = atlas.charts.back();
  EXPECT_TRUE(std::binary_search(base.vertices.begin(), base.vertices.end(), p.basis().base_vertex));
  EXPECT_GE(std::set<GroupWord>(base.face_words.begin(), base.face_words.end()).size(), 8u);
}

TEST(HyperbolicAtlas, TransitionsHoldOnEverySharedVertex) {
  const test::StructureRun& p = genus_two();
  const HyperbolicAtlas& atlas = genus_two_atlas();
  EXPECT_LT(atlas.max_transition_residual, 1e-9);
  EXPECT_LT(atlas.max_klein_transition_residual, 1e-9);
  // Every side chart overlaps the interior and the base-point chart.
  std::set<std::pair<int, int>> pairs;
  std::size_t checked = 0;
  const Eigen::Matrix3d J = hyperbolic::lorentz_form();
  for (const AtlasTransition& t : atlas.transitions) {
    pairs.insert({t.from, t.to});
    checked += t.shared_vertices;
    EXPECT_GT(t.shared_faces, 0u);
    EXPECT_LE(t.residual, atlas.max_transition_residual);
    // The word printed is the map: parsed back and multiplied out, between the two charts'
    // origins, it gives the same matrix.
    const QuadFrame Jq = QuadPoint(1, 1, -1).asDiagonal();
    const QuadFrame& to = atlas.charts[std::size_t(t.to)].origin;
    const Eigen::Matrix3d again =
        QuadFrame(Jq * to.transpose() * Jq *
                  quad_word_matrix(p.group(), parse_word(p.group(), word_string(p.group(), t.word))) *
                  atlas.charts[std::size_t(t.from)].origin)
            .cast<double>();
    EXPECT_LT((again - t.map).cwiseAbs().maxCoeff(), 1e-12 * t.map.cwiseAbs().maxCoeff());
    // In SO+(2,1): a real projective map of the Klein disk onto itself.
    EXPECT_LT((t.map.transpose() * J * t.map - J).cwiseAbs().maxCoeff(), 1e-9 * t.map.squaredNorm());
    EXPECT_NEAR(t.map.determinant(), 1.0, 1e-9 * t.map.squaredNorm());
    EXPECT_GT(t.map(2, 2), 0.0);
    // The Klein matrix is the Möbius map's klein_matrix (the conjugation by β of §5.3).
    const Eigen::Matrix3d k = hyperbolic::klein_matrix(hyperbolic::mobius_from_klein(t.map));
    EXPECT_LT((k - t.map).cwiseAbs().maxCoeff(), 1e-9 * t.map.cwiseAbs().maxCoeff());
  }
  for (int side = 1; side <= 4; ++side) {
    EXPECT_TRUE(pairs.count({0, side})) << "interior / side chart " << side;
    EXPECT_TRUE(pairs.count({side, 5})) << "side chart " << side << " / base point";
  }
  EXPECT_GT(checked, 1000u);
}

// The layout's frames, developed in long double, lie in O(2,1) only to |F^T J F - J| ~ 7e-16 e^(2d)
// (2e-12 near the seams of the 1M-face genus 2). Charts walk along their seams by quotients of
// frames, and with J F^T J as the inverse each quotient was off by that much: the 1M atlas's side
// b1 chart drifted 1.25e-9 from the layout, its transitions 3.8e-9, where the sides matched to
// 1.2e-11. Here the frames are moved off the group by F diag(1 + 1e-11, 1, 1), which keeps every
// vertex where it was (the third column) and so the sides' match: the charts must not notice.
TEST(HyperbolicAtlas, FramesSlightlyOffTheLorentzGroupKeepTheCharts) {
  const test::StructureRun& p = genus_two();
  HyperbolicLayout off_group = p.layout();
  QuadFrame stretch = QuadFrame::Identity();
  stretch(0, 0) += Quad(1e-11);
  for (QuadFrame& f : off_group.halfedge_frame)
    if (f(2, 2) != 0) f = f * stretch;  // boundary halfedges keep their zero frames
  const HyperbolicAtlas off = hyperbolic_atlas(p.domain(), off_group, p.group());
  const HyperbolicAtlas& on = genus_two_atlas();
  ASSERT_EQ(off.charts.size(), on.charts.size());
  // Before the charts used exact frame inverses: transitions 1.0e-8 and seams up to 3.2e-9 here;
  // now 2.3e-12 and 2.4e-12, as on the layout's own frames (2.3e-12).
  EXPECT_LT(off.max_transition_residual, 1e-11);
  EXPECT_LT(off.max_klein_transition_residual, 1e-11);
  for (std::size_t c = 0; c < off.charts.size(); ++c) {
    EXPECT_EQ(off.charts[c].name, on.charts[c].name);
    EXPECT_LT(off.charts[c].seam_mismatch, 1e-11) << off.charts[c].name;
  }
  EXPECT_TRUE(off.all_injective);
  EXPECT_TRUE(off.covers_every_face);
}

}  // namespace
}  // namespace erlangen
