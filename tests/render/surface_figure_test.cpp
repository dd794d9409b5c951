#include "erlangen/render/surface_figure.hpp"

#include "erlangen/mesh/surface_builder.hpp"

#include "../test_meshes.hpp"
#include "../test_support.hpp"

#include <cairo.h>

#include <gtest/gtest.h>

#include <memory>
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
    if (const auto* line = std::get_if<render::Polyline>(&item);
        line && line->style.stroke == render::categorical_color(0))
      ++loop_segments;
    if (const auto* text = std::get_if<render::Text>(&item); text && text->text == "a1") ++labels;
  }
  EXPECT_GT(faces, std::size_t(s.mesh.face_count()) / 4);
  EXPECT_LT(faces, std::size_t(s.mesh.face_count()) * 3 / 4);
  // Seen from 40 degrees above the torus' plane, the near half of the outer equator faces the
  // viewer and the far half does not (its faces are culled, so it is not drawn).
  EXPECT_GT(loop_segments, std::size_t(n) / 3 + 1);  // + 1: the legend's swatch
  EXPECT_LT(loop_segments, std::size_t(n) * 3 / 4);
  EXPECT_EQ(labels, 2u);  // on the loop and in the legend
  EXPECT_THROW(render::surface_figure(s.mesh, {}, {equator}, {"a1"}, 0), std::invalid_argument);
  EXPECT_NO_THROW(render::to_svg(scene));
}

// The z-buffered image (forced on a small mesh) against the painter's polygons: the same
// drawing up to edge pixels, the loop drawn as vectors over it where it is visible.
TEST(SurfaceFigure, RasterMatchesThePaintersVersion) {
  const int n = 60, m = 30;
  const Surface s = build_surface(test::grid_torus(n, m));
  std::vector<Index> vertex_of(s.input_vertex.size());
  for (Index v = 0; v < Index(s.input_vertex.size()); ++v) vertex_of[std::size_t(s.input_vertex[std::size_t(v)])] = v;
  SurfaceLoop equator;
  for (int i = 0; i <= n; ++i) equator.vertices.push_back(vertex_of[std::size_t((i % n) * m)]);
  for (int i = 0; i < n; ++i)
    equator.halfedges.push_back(
        halfedge_between(s.mesh, equator.vertices[std::size_t(i)], equator.vertices[std::size_t(i + 1)]));
  render::SurfaceFigureOptions vector_options, raster_options;
  raster_options.max_vector_faces = 10;
  const render::Scene vector =
      render::surface_figure(s.mesh, s.positions, {equator}, {"a1"}, equator.vertices[0], vector_options);
  const render::Scene raster =
      render::surface_figure(s.mesh, s.positions, {equator}, {"a1"}, equator.vertices[0], raster_options);
  std::size_t images = 0, polygons = 0, loop_edges = 0;
  for (const render::Item& item : raster.items) {
    images += std::holds_alternative<render::Image>(item);
    polygons += std::holds_alternative<render::Polygon>(item);
    if (const auto* line = std::get_if<render::Polyline>(&item);
        line && line->style.stroke == render::categorical_color(0))
      loop_edges += line->points.size() - 1;
  }
  EXPECT_EQ(images, 1u);
  EXPECT_EQ(polygons, 0u);
  EXPECT_GT(loop_edges, std::size_t(n) / 3 + 1);  // the near half of the equator, and the legend swatch
  EXPECT_LT(loop_edges, std::size_t(n) * 3 / 4);

  const auto dir = test::temp_dir("surface_raster");
  render::write_png(vector, (dir / "vector.png").string());
  render::write_png(raster, (dir / "raster.png").string());
  using Surface_ = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
  const Surface_ a(cairo_image_surface_create_from_png((dir / "vector.png").c_str()), cairo_surface_destroy);
  const Surface_ b(cairo_image_surface_create_from_png((dir / "raster.png").c_str()), cairo_surface_destroy);
  ASSERT_EQ(cairo_surface_status(a.get()), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_surface_status(b.get()), CAIRO_STATUS_SUCCESS);
  const int width = cairo_image_surface_get_width(a.get()), height = cairo_image_surface_get_height(a.get());
  ASSERT_EQ(width, cairo_image_surface_get_width(b.get()));
  ASSERT_EQ(height, cairo_image_surface_get_height(b.get()));
  // Pixels whose colour differs by more than 24 in some channel: edge and seam pixels only.
  long covered = 0, different = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto pa = reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(a.get()) +
                                                             y * cairo_image_surface_get_stride(a.get()))[x];
      const auto pb = reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(b.get()) +
                                                             y * cairo_image_surface_get_stride(b.get()))[x];
      covered += (pa & 0xffffffu) != 0xffffffu;
      int worst = 0;
      for (int shift : {0, 8, 16})
        worst = std::max(worst, std::abs(int((pa >> shift) & 255u) - int((pb >> shift) & 255u)));
      different += worst > 24;
    }
  EXPECT_GT(covered, long(width) * height / 10);
  EXPECT_LT(different, covered / 20);
  std::printf("raster against painter's: %ld of %ld covered pixels differ\n", different, covered);
}

}  // namespace
}  // namespace erlangen
