// The Fuchsian group depends only on the conformal structure and the marking: rescaling the
// input changes it at most by a conjugation. Compared through
// conjugation invariants, the traces of generators and of a few products.
#include "erlangen/structure/atlas.hpp"

#include "structure_pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  const test::Pipeline original = test::run_pipeline(soup);
  PolygonSoup scaled = soup;
  for (Vec3& x : scaled.positions) x *= 3.7;
  const test::Pipeline rescaled = test::run_pipeline(scaled, original.basis.base_vertex);
  for (const Eigen::Matrix3d& g : original.group.generators) EXPECT_GT(su11_trace_of_lorentz(g), 2.0);
  EXPECT_NEAR(rescaled.metric.flow.total_area, 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  expect_same_traces(original.group, rescaled.group, kRelative);
}

// Renumbering the input's vertices is not tested here: canonical_basis refines the mesh by edge
// splits whose order follows the vertex and halfedge numbering, and the triangulation (not only
// the numbering) of the refined mesh depends on that order. On this mesh the same four loops come
// out (vertex for vertex) but the sorted refined edge lengths differ by up to 4e-4, so the two
// runs uniformize slightly different discrete conformal structures and the traces differ by
// 1e-6 to 1e-3 relative: a discretization difference, not a conjugation.

}  // namespace
}  // namespace erlangen
