// The Fuchsian group depends only on the conformal structure and the marking: rescaling the
// input changes it at most by a conjugation. Compared through
// conjugation invariants, the traces of generators and of a few products.
#include "erlangen/structure/atlas.hpp"

#include "erlangen/topology/refined_metric.hpp"

#include "structure_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace erlangen {
namespace {

// |trace| of the SU(1,1) lift of eta(word) for the generators and a few products.
std::vector<double> trace_invariants(const FuchsianGroup& group) {
  const std::vector<GroupWord> words = {{1}, {2}, {3}, {4}, {1, 2}, {1, -2}, {1, 3}, {2, 4}, {1, 2, -1, -2}, {1, 2, 3}};
  std::vector<double> traces;
  for (const GroupWord& w : words) traces.push_back(su11_trace_of_lorentz(word_matrix(group, w)));
  return traces;
}

void expect_same_traces(const FuchsianGroup& a, const FuchsianGroup& b, double relative) {
  const std::vector<double> ta = trace_invariants(a), tb = trace_invariants(b);
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_NEAR(ta[i], tb[i], relative * ta[i]) << "invariant " << i;
}

// Circle packing's intersection angles come from the Euclidean input and do not change under
// scaling, so both runs solve the same discrete problem from different starting radii. The flow
// stops at max |K| <= 1e-10 * 2π; the conformal factors then differ by up to that over the
// smallest eigenvalue of the flow's Hessian (~1e-3 to 1e-4 at 6k vertices), ~1e-7 to 1e-6 in log
// radius, and short words' traces (5 to 240 here) move by about that relative. The polishing step
// usually takes both to rounding (observed: 2e-12), so 1e-6 is what the flow guarantees, and it is
// still far below what any change of marking or metric does (percent-level).
constexpr double kRelative = 1e-6;

TEST(GroupInvariance, RescaledInputGivesTheSameGroup) {
  const PolygonSoup soup = test::genus_soup(2, 6000);
  const test::StructureRun original = test::structure_run(soup);
  PolygonSoup scaled = soup;
  for (Vec3& x : scaled.positions) x *= 3.7;
  const test::StructureRun rescaled = test::structure_run(scaled, original.basis().base_vertex);
  for (const Eigen::Matrix3d& g : original.group().generators) EXPECT_GT(su11_trace_of_lorentz(g), 2.0);
  EXPECT_NEAR(rescaled.metric().flow.total_area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  expect_same_traces(original.group(), rescaled.group(), kRelative);
}

// Renumbering the input's vertices, with the base vertex carried through the permutation. The
// flow runs on the input, whose circle-packing problem does not depend on the numbering, and its
// metric is carried to the refined mesh exactly (refined_hyperbolic_lengths), so the refinement's
// order (which follows the numbering) changes the triangulation of the refined mesh but not the
// hyperbolic surface. The group then depends only on the loops' homotopy classes: where the basis
// gives the same classes, the generators' traces agree to the flow's accuracy (observed: 1e-14
// to 3e-14 relative, the flow polishing both to rounding), and where it does not (a tie in a shortest path broken by
// index), they would differ at the percent level, far above kRenumbered.
constexpr double kRenumbered = 1e-9;

TEST(GroupInvariance, RenumberedInputGivesTheSameGroup) {
  const PolygonSoup soup = test::genus_soup(2, 3000);
  const test::StructureRun original = test::structure_run(soup);
  // A fixed pseudo-random permutation of the soup's vertices.
  std::vector<Index> to_new(soup.positions.size());
  for (std::size_t v = 0; v < to_new.size(); ++v) to_new[v] = Index(v);
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  for (std::size_t v = to_new.size() - 1; v > 0; --v) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(to_new[v], to_new[std::size_t((state >> 33) % (v + 1))]);
  }
  PolygonSoup renumbered = soup;
  for (std::size_t v = 0; v < to_new.size(); ++v) renumbered.positions[std::size_t(to_new[v])] = soup.positions[v];
  for (Triangle& t : renumbered.triangles)
    for (Index& v : t) v = to_new[std::size_t(v)];
  ASSERT_NE(to_new[std::size_t(original.surface.input_vertex[std::size_t(original.basis().base_vertex)])],
            original.surface.input_vertex[std::size_t(original.basis().base_vertex)]);
  // The base vertex: built mesh -> soup -> renumbered soup -> renumbered built mesh.
  const Surface built = build_surface(renumbered);
  const Index soup_base = to_new[std::size_t(original.surface.input_vertex[std::size_t(original.basis().base_vertex)])];
  const Index base =
      Index(std::find(built.input_vertex.begin(), built.input_vertex.end(), soup_base) - built.input_vertex.begin());
  ASSERT_LT(base, built.mesh.vertex_count());
  const test::StructureRun moved = test::structure_run(renumbered, base);
  EXPECT_LT(moved.group().relation_residual, 1e-9);
  const std::vector<double> ta = trace_invariants(original.group()), tb = trace_invariants(moved.group());
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_NEAR(ta[i], tb[i], kRenumbered * ta[i]) << "invariant " << i;
}

}  // namespace
}  // namespace erlangen
