// The genus >= 2 pipeline up to the Fuchsian group, for the structure tests. `base_vertex` is a
// vertex of the built mesh (Surface::input_vertex maps it to the soup).
#pragma once

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace erlangen::test {

struct Pipeline {
  Surface surface;
  CanonicalBasis basis;
  Uniformization metric;
  FundamentalDomain domain;
  HyperbolicLayout layout;
  FuchsianGroup group;
};

inline PolygonSoup genus_soup(int genus, long faces) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = genus;
  options.target_faces = faces;
  return generate_surface(options);
}

inline Pipeline run_pipeline(const PolygonSoup& soup, std::optional<Index> base_vertex = std::nullopt,
                             ConformalScheme scheme = ConformalScheme::CirclePacking) {
  Pipeline p;
  p.surface = build_surface(soup);
  const Surface& s = p.surface;
  CanonicalBasisOptions basis_options;
  basis_options.base_vertex = base_vertex;
  p.basis = canonical_basis(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), basis_options);
  EXPECT_EQ(p.basis.status, CanonicalBasisStatus::Ok) << p.basis.reason;
  UniformizationOptions u;
  u.scheme = scheme;
  p.metric = uniformize(p.basis.refined.mesh, p.basis.refined.lengths, u);
  EXPECT_TRUE(p.metric.flow.converged()) << p.metric.flow.reason;
  p.domain = fundamental_domain(p.basis);
  const auto& surface_halfedge = p.domain.surface_halfedge;
  const EdgeData<double>& lengths = p.metric.flow.lengths;
  const auto length = [&](Index h) { return lengths[HalfedgeMesh::edge(surface_halfedge[h])]; };
  p.layout = layout_hyperbolic_disk(p.domain.disk, length);
  p.group = fuchsian_group(p.domain, p.layout, length);
  return p;
}

inline Pipeline run_pipeline(int genus, long faces, ConformalScheme scheme = ConformalScheme::CirclePacking) {
  return run_pipeline(genus_soup(genus, faces), std::nullopt, scheme);
}

// Built-in genus 2 at 20k faces (the size at which the layout reaches the 1e-9 side mismatch),
// computed once per test run.
inline const Pipeline& shared_genus_two() {
  static const Pipeline p = run_pipeline(2, 20000);
  return p;
}

}  // namespace erlangen::test
