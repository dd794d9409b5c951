#include "erlangen/render/surface_figure.hpp"

#include "erlangen/mesh/surface_builder.hpp"

#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <variant>

namespace erlangen {
namespace {

Index halfedge_between(const HalfedgeMesh& mesh, Index from, Index to) {
  const Index start = mesh.vertex_halfedge(from);
  Index h = start;
  do {
    if (mesh.head(h) == to) return h;
    h = mesh.next_outgoing(h);
  } while (h != start);
  return kInvalidIndex;
}

// A torus seen from above at an angle: about half its faces face the viewer, the outer equator
// (a loop) is drawn in its colour where it is visible and labelled, with a legend entry.
TEST(SurfaceFigure, CullsBackFacesAndDrawsTheLoopInItsColour) {
  const int n = 40, m = 20;
  const Surface s = build_surface(test::grid_torus(n, m));
  std::vector<Index> vertex_of(s.input_vertex.size());
  for (Index v = 0; v < Index(s.input_vertex.size()); ++v) vertex_of[std::size_t(s.input_vertex[std::size_t(v)])] = v;
  SurfaceLoop equator;  // the outer ring j = 0, file vertices i * m
  for (int i = 0; i <= n; ++i) equator.vertices.push_back(vertex_of[std::size_t((i % n) * m)]);
  for (int i = 0; i < n; ++i) {
    const Index h = halfedge_between(s.mesh, equator.vertices[std::size_t(i)], equator.vertices[std::size_t(i + 1)]);
    ASSERT_NE(h, kInvalidIndex);
    equator.halfedges.push_back(h);
  }
  const render::Scene scene = render::surface_figure(s.mesh, s.positions, {equator}, {"a1"}, equator.vertices[0]);
  std::size_t faces = 0, loop_segments = 0, labels = 0;
  for (const render::Item& item : scene.items) {
    if (std::holds_alternative<render::Polygon>(item)) ++faces;
    if (const auto* line = std::get_if<render::Polyline>(&item); line && line->style.stroke == render::categorical_color(0)) ++loop_segments;
    if (const auto* text = std::get_if<render::Text>(&item); text && text->text == "a1") ++labels;
  }
  EXPECT_GT(faces, std::size_t(s.mesh.face_count()) / 4);
  EXPECT_LT(faces, std::size_t(s.mesh.face_count()) * 3 / 4);
  // Seen from 40 degrees above the torus' plane, the near half of the outer equator faces the
  // viewer and the far half does not (its faces are culled, so it is not drawn).
  EXPECT_GT(loop_segments, std::size_t(n) / 3 + 1);  // + 1: the legend's swatch
  EXPECT_LT(loop_segments, std::size_t(n) * 3 / 4);
  EXPECT_EQ(labels, 2u);                           // on the loop and in the legend
  EXPECT_THROW(render::surface_figure(s.mesh, {}, {equator}, {"a1"}, 0), std::invalid_argument);
  EXPECT_NO_THROW(render::to_svg(scene));
}

}  // namespace
}  // namespace erlangen
