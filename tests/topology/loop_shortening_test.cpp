#include "erlangen/topology/loop_shortening.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/topology/basis_check.hpp"

#include <gtest/gtest.h>

namespace erlangen {
namespace {

double length_in(const SurfaceLoop& loop, const EdgeData<double>& lengths) {
  double l = 0;
  for (Index h : loop.halfedges) l += lengths[HalfedgeMesh::edge(h)];
  return l;
}

// After the flow the basis is shortened in the hyperbolic metric: shorter in total, no loop
// longer, and still a canonical basis by the independent checks.
TEST(LoopShortening, HyperbolicMetricShortensAndKeepsTheSchema) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 3;
  options.target_faces = 3000;
  const Surface s = build_surface(generate_surface(options));
  const CanonicalBasis basis = canonical_basis(s.mesh, edge_lengths_from_positions(s.mesh, s.positions));
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok) << basis.reason;
  const Uniformization metric = uniformize(basis.refined.mesh, basis.refined.lengths);
  ASSERT_TRUE(metric.flow.converged());
  const EdgeData<double>& hyperbolic = metric.mesh_lengths;

  const LoopShortening shortened = shorten_loops(basis, hyperbolic);
  EXPECT_TRUE(shortened.verified);
  EXPECT_GT(shortened.replaced, 0);
  double before = 0, after = 0;
  ASSERT_EQ(shortened.loops.size(), basis.loops.size());
  for (std::size_t i = 0; i < basis.loops.size(); ++i) {
    before += length_in(basis.loops[i], hyperbolic);
    after += length_in(shortened.loops[i], hyperbolic);
    EXPECT_LE(length_in(shortened.loops[i], hyperbolic), length_in(basis.loops[i], hyperbolic) * (1 + 1e-12))
        << basis.names[i];
    EXPECT_NEAR(shortened.loops[i].length, length_in(shortened.loops[i], basis.refined.lengths),
                1e-9 * shortened.loops[i].length);
  }
  EXPECT_NEAR(shortened.total_length_before, before, 1e-9 * before);
  EXPECT_NEAR(shortened.total_length_after, after, 1e-9 * after);
  EXPECT_LT(after, before);
  // Independently: simple loops meeting only at the base, one disk with the canonical word.
  EXPECT_EQ(loop_system_defect(basis.refined.mesh, shortened.loops, basis.base_vertex), "");
  const CutReading reading = read_cut_along_loops(basis.refined.mesh, shortened.loops, basis.names, basis.base_vertex);
  EXPECT_EQ(reading.euler_characteristic, 1);
  EXPECT_EQ(reading.word_string, relation_string(3));
  // A second round in the same metric finds nothing left to shorten... beyond the pass limit's
  // leftovers: it never lengthens.
  CanonicalBasis again = basis;
  again.loops = shortened.loops;
  const LoopShortening twice = shorten_loops(again, hyperbolic);
  EXPECT_LE(twice.total_length_after, after * (1 + 1e-12));
}

}  // namespace
}  // namespace erlangen
