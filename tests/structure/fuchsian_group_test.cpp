#include "erlangen/structure/fuchsian_group.hpp"

#include "structure_test_support.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <iostream>
#include <map>
#include <utility>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

using test::StructureRun;
StructureRun run(int genus, long faces) { return test::structure_run(genus, faces); }

TEST(HyperbolicLayout, EmbedsTheDomainIsometrically) {
  const StructureRun p = run(2, 3000);
  EXPECT_LT(p.layout().max_relative_edge_error, 1e-10);
  for (const auto& z : p.layout().poincare) EXPECT_LT(std::abs(z), 1.0);
  // Every face keeps its orientation: counter-clockwise in the Klein model (straight triangles).
  const HalfedgeMesh& d = p.domain().disk;
  for (Index f = 0; f < d.face_count(); ++f) {
    const Triangle t = d.face_vertices(f);
    auto klein = [&](Index v) -> Eigen::Vector2d {
      return Eigen::Vector2d(p.layout().hyperboloid[v].x(), p.layout().hyperboloid[v].y()) /
             p.layout().hyperboloid[v].z();
    };
    const Eigen::Vector2d a = klein(t[0]), b = klein(t[1]), c = klein(t[2]);
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.0) << "face " << f;
  }
}

// At genus 3 the handle order matters: the paper's assignment (eta(a_i) pairing the b_i sides)
// cannot satisfy a1 b1 a1^-1 b1^-1 a2 ... in its word convention, while pairing each generator's
// own sides does (fuchsian_group.hpp). Genus 2 cannot tell the two apart.
TEST(FuchsianGroup, AtGenusThreeEachGeneratorPairsTheSidesOfItsName) {
  const StructureRun p = run(3, 10000);
  std::map<std::string, Eigen::Matrix3d> by_label;
  for (std::size_t k = 0; k < p.domain().sides.size(); ++k)
    by_label[p.domain().sides[k].label] = p.group().side_maps[k];
  FuchsianGroup other = p.group();
  other.generators.clear();
  for (int i = 1; i <= 3; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    EXPECT_LT((p.group().generators[2 * i - 2] - by_label.at(a + "^-1")).norm(), 1e-12 * by_label.at(a + "^-1").norm());
    EXPECT_LT((p.group().generators[2 * i - 1] - by_label.at(b)).norm(), 1e-12 * by_label.at(b).norm());
    other.generators.push_back(by_label.at(b));
    other.generators.push_back(by_label.at(a + "^-1"));
  }
  const double ours = relation_residual_on_domain(p.group().generators, p.domain(), p.layout());
  const double theirs = relation_residual_on_domain(other.generators, p.domain(), p.layout());
  // The generators rounded to double lose digits when carried to corners ~8 out (e^8 growth), so
  // `ours` sits well above the pipeline's own extended-precision residual; the two assignments
  // are still apart by five orders of magnitude and more.
  EXPECT_LT(ours, 1e-5);
  EXPECT_LT(p.group().relation_residual, 1e-7);
  EXPECT_GT(theirs, 1e-2);
}

TEST(FuchsianGroup, SidesPairAndTheCanonicalRelationHolds) {
  // Genus 2 at the demo's size; genus 4 and 5 are in high_genus_test.cpp.
  for (int genus : {2}) {
    SCOPED_TRACE("genus " + std::to_string(genus));
    const StructureRun& p = test::shared_genus_two();
    EXPECT_LT(p.group().max_side_mismatch, 1e-9);
    EXPECT_LT(p.group().relation_residual, 1e-9);
    ASSERT_EQ(p.group().generators.size(), std::size_t(2 * genus));
    const Eigen::Matrix3d J = Eigen::Vector3d(1, 1, -1).asDiagonal();
    for (const Eigen::Matrix3d& g : p.group().generators) {
      EXPECT_LT((g.transpose() * J * g - J).cwiseAbs().maxCoeff() / g.squaredNorm(), 1e-12);  // in O(2,1)
      EXPECT_NEAR(g.determinant(), 1.0, 1e-9);
      EXPECT_GT(g(2, 2), 0.0);                   // preserves t > 0
      EXPECT_GT(su11_trace_of_lorentz(g), 2.0);  // hyperbolic
    }
  }
}

// |F^T J F - J| over the layout's frames, and the largest frame's t^2 (the scale of its rounding).
std::pair<long double, long double> frames_off_the_group(const HyperbolicLayout& layout) {
  const QuadFrame J = QuadPoint(1, 1, -1).asDiagonal();
  long double worst = 0, scale = 0;
  for (const QuadFrame& f : layout.halfedge_frame) {
    if (f(2, 2) == 0) continue;  // a boundary halfedge
    const Eigen::Matrix<long double, 3, 3> defect = QuadFrame(f.transpose() * J * f - J).cast<long double>();
    worst = std::max(worst, defect.cwiseAbs().maxCoeff());
    scale = std::max(scale, static_cast<long double>(f(2, 2) * f(2, 2)));
  }
  return {worst, scale};
}

// The frames, developed in long double, are handed out on SO+(2,1) to their rounding, so that
// J F^T J (lorentz_inverse) is their inverse. Without the projection this layout's were off by
// 79 eps_ld t^2 (2.4e-15; 2.2e-12 at 1M faces), with it 0.80 eps_ld t^2 (2.4e-17).
TEST(HyperbolicLayout, FramesLieOnTheLorentzGroupToRounding) {
  const StructureRun p = run(2, 3000);
  const auto [off, t2] = frames_off_the_group(p.layout());
  std::cout << "layout frames off the group by " << double(off) << " = " << double(off / (LDBL_EPSILON * t2))
            << " eps_ld t^2\n";
  EXPECT_LT(off, 4 * LDBL_EPSILON * t2);
}

// Frames off the group by a known amount (each times diag(1 + 1e-11, 1, 1), which moves no
// vertex) spoil the side maps, quotients J F^T J F'; projected back (lorentz_projected) the group
// pairs the sides and meets the relation as from the layout's own frames. Observed: sides 2.3e-13
// -> 7.0e-10 -> 2.3e-13, relation 7.8e-13 -> 8.7e-10 -> 7.8e-13 (equal to 1e-4 relative).
TEST(FuchsianGroup, FramesProjectedBackOntoTheGroupPairTheSidesAsBefore) {
  const StructureRun p = run(2, 3000);
  const auto length = [&](Index h) { return p.hyperbolic()[HalfedgeMesh::edge(p.domain().surface_halfedge[h])]; };
  HyperbolicLayout off = p.layout(), projected = p.layout();
  QuadFrame stretch = QuadFrame::Identity();
  stretch(0, 0) += Quad(1e-11);
  for (std::size_t h = 0; h < off.halfedge_frame.size(); ++h) {
    if (off.halfedge_frame[h](2, 2) == 0) continue;  // a boundary halfedge's zero frame
    off.halfedge_frame[h] = off.halfedge_frame[h] * stretch;
    projected.halfedge_frame[h] = lorentz_projected(off.halfedge_frame[h]);
  }
  const FuchsianGroup spoiled = fuchsian_group(p.domain(), off, length);
  const FuchsianGroup restored = fuchsian_group(p.domain(), projected, length);
  std::cout << "sides " << p.group().max_side_mismatch << " off " << spoiled.max_side_mismatch << " projected "
            << restored.max_side_mismatch << "; relation " << p.group().relation_residual << " off "
            << spoiled.relation_residual << " projected " << restored.relation_residual << "\n";
  EXPECT_GT(spoiled.max_side_mismatch, 100 * p.group().max_side_mismatch);
  EXPECT_GT(spoiled.relation_residual, 100 * p.group().relation_residual);
  EXPECT_LT(restored.max_side_mismatch, 1.01 * p.group().max_side_mismatch);
  EXPECT_LT(restored.relation_residual, 1.01 * p.group().relation_residual);
}

}  // namespace
}  // namespace erlangen
