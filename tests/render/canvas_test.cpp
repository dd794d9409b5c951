#include "erlangen/render/canvas.hpp"

#include "erlangen/core/error.hpp"
#include "../test_support.hpp"
#include "render_test_support.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <set>

namespace erlangen::render {
namespace {

using test::count_of;

constexpr double kPi = std::numbers::pi;

Style solid(Rgb fill) {
  Style s;
  s.fill = fill;
  s.filled = true;
  s.stroke_width = 0;
  return s;
}

Scene one_of_each() {
  Scene scene;
  scene.view = {-2, -1, 2, 1};
  scene.width = 400;
  scene.height = 200;
  Style dashed;
  dashed.dash = {4, 2};
  dashed.opacity = 0.5;
  scene.items.push_back(Polyline{{{-2, 1}, {2, -1}, {0, 0}}, Style{}});
  scene.items.push_back(Polyline{{{-1, 0}, {1, 0}}, dashed});
  scene.items.push_back(Polygon{{{0, 0}, {1, 0}, {1, 1}}, solid({255, 0, 0})});
  scene.items.push_back(Circle{{0, 0}, 0.5, Style{}});
  scene.items.push_back(Circle{{1, 0}, 0.1, solid({0, 0, 255})});
  scene.items.push_back(Circle{{-1, 0}, 0.1, Style{}});
  scene.items.push_back(Arc{{0, 0}, 1.0, 0.0, kPi / 2, Style{}});
  scene.items.push_back(Arc{{0, 0}, 1.0, kPi, 0.0, Style{}});
  scene.items.push_back(Text{{0, 0}, "a<b & \"c\"", 12});
  scene.items.push_back(Text{{1, 1}, "rotated", 10, TextAnchor::Middle, TextBaseline::Top, {0, 0, 0}, 90});
  return scene;
}

TEST(RenderCanvas, SvgIsWellFormedAndHasOneElementPerPrimitive) {
  const std::string svg = to_svg(one_of_each());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("viewBox=\"0 0 400 200\""), std::string::npos);
  EXPECT_NE(svg.find("width=\"400\" height=\"200\""), std::string::npos);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_EQ(count_of(svg, "<polyline"), 2);
  EXPECT_EQ(count_of(svg, "<polygon"), 1);
  EXPECT_EQ(count_of(svg, "<circle"), 3);
  EXPECT_EQ(count_of(svg, "<path"), 2);
  EXPECT_EQ(count_of(svg, "<text"), 2);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"4,2\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-opacity=\"0.5\""), std::string::npos);
}

TEST(RenderCanvas, XmlCheckerRejectsBrokenDocuments) {
  // The checker itself must be able to fail, or the test above proves nothing.
  EXPECT_NE(test::xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(test::xml_problem("<svg><text>a<b</text></svg>"), "");
  EXPECT_NE(test::xml_problem("<svg a=1/>"), "");
  EXPECT_NE(test::xml_problem("<svg/><svg/>"), "");
  EXPECT_NE(test::xml_problem("<svg>&nbsp;</svg>"), "");
  EXPECT_EQ(test::xml_problem("<svg a=\"1\"><g/>x &amp; y</svg>\n"), "");
}

TEST(RenderCanvas, ViewBoxCornersMapToPixelCorners) {
  const Scene scene = one_of_each();
  EXPECT_TRUE(to_pixel(scene, {-2, 1}).isApprox(Vec2(0, 0)));      // top-left, y up in the world
  EXPECT_TRUE(to_pixel(scene, {2, -1}).isApprox(Vec2(400, 200)));  // bottom-right
  EXPECT_TRUE(to_pixel(scene, {-2, -1}).isApprox(Vec2(0, 200)));
  EXPECT_DOUBLE_EQ(pixels_per_unit(scene), 100.0);
  // The SVG carries exactly these pixel coordinates.
  EXPECT_NE(to_svg(scene).find("<polyline points=\"0,0 400,200 200,100\""), std::string::npos);
  EXPECT_NE(to_svg(scene).find("<circle cx=\"200\" cy=\"100\" r=\"50\""), std::string::npos);
}

TEST(RenderCanvas, MismatchedAspectIsScaledUniformlyAndCentred) {
  Scene scene;
  scene.view = {-1, -1, 1, 1};
  scene.width = 400;
  scene.height = 200;
  EXPECT_TRUE(to_pixel(scene, {-1, -1}).isApprox(Vec2(100, 200)));
  EXPECT_TRUE(to_pixel(scene, {1, 1}).isApprox(Vec2(300, 0)));
  EXPECT_DOUBLE_EQ(pixels_per_unit(scene), 100.0);
}

TEST(RenderCanvas, ArcsRunCounterclockwiseWhenEndExceedsStart) {
  Scene scene;
  scene.view = {-1, -1, 1, 1};
  scene.width = scene.height = 200;
  scene.items.push_back(Arc{{0, 0}, 1.0, 0.0, kPi / 2, Style{}});  // (1,0) -> (0,1), through 45 deg
  scene.items.push_back(Arc{{0, 0}, 1.0, kPi / 2, 0.0, Style{}});  // back, clockwise
  scene.items.push_back(Arc{{0, 0}, 0.5, 0.0, 2 * kPi, Style{}});  // full turn
  const std::string svg = to_svg(scene);
  EXPECT_NE(svg.find("d=\"M200,100 A100,100 0 0 0 100,0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("d=\"M100,0 A100,100 0 0 1 200,100\""), std::string::npos) << svg;
  // A full circle needs several pieces: one SVG arc with equal end points draws nothing.
  const auto full = svg.find("A50,50");
  ASSERT_NE(full, std::string::npos);
  EXPECT_EQ(count_of(svg.substr(full, svg.find('"', full) - full), " A"), 3);  // 4 pieces: " A" x3 + "A"
}

TEST(RenderCanvas, InvalidScenesAreRejected) {
  Scene scene;
  scene.width = 0;
  EXPECT_THROW(to_svg(scene), std::invalid_argument);
  scene.width = 10;
  scene.view = {0, 0, 0, 1};
  EXPECT_THROW(to_svg(scene), std::invalid_argument);
  scene.view = {0, 0, 1, std::nan("")};
  EXPECT_THROW(to_pixel(scene, {0, 0}), std::invalid_argument);
  scene.view = {0, 0, 1, 1};
  EXPECT_NO_THROW(to_svg(scene));
  // Bad items are refused by both back-ends, not drawn as something else.
  const auto path = test::temp_dir("canvas_invalid") / "bad.png";
  for (const Item& bad : {Item{Polyline{{{0, 0}, {std::nan(""), 1}}, Style{}}}, Item{Circle{{0, 0}, -1.0, Style{}}},
                          Item{Arc{{0, 0}, 1.0, 0.0, INFINITY, Style{}}}, Item{Text{{0, 0}, "t", 0.0}}}) {
    scene.items = {bad};
    EXPECT_THROW(to_svg(scene), std::invalid_argument);
    EXPECT_THROW(write_png(scene, path.string()), std::invalid_argument);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RenderCanvas, UnwritablePathsThrowInputErrorNamingThePath) {
  const std::string svg_path = "/nonexistent-erlangen-dir/figure.svg",
                    png_path = "/nonexistent-erlangen-dir/figure.png";
  try {
    write_svg(one_of_each(), svg_path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(svg_path), std::string::npos) << e.what();
  }
  try {
    write_png(one_of_each(), png_path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(png_path), std::string::npos) << e.what();
  }
}

TEST(RenderCanvas, SvgFileHoldsTheDocument) {
  const auto path = test::temp_dir("canvas_svg") / "scene.svg";
  write_svg(one_of_each(), path.string());
  EXPECT_EQ(test::read_text(path), to_svg(one_of_each()));
}

TEST(RenderCanvas, PngHasSignatureAndRequestedSize) {
  Scene scene = one_of_each();
  scene.width = 321;
  scene.height = 123;
  const auto path = test::temp_dir("canvas_png") / "scene.png";
  write_png(scene, path.string());
  const test::PngHeader h = test::png_header(path);
  EXPECT_TRUE(h.signature_ok);
  EXPECT_EQ(h.width, 321u);
  EXPECT_EQ(h.height, 123u);
}

// Reads a PNG back with cairo; pixels as 0xAARRGGBB (premultiplied; all test pixels are opaque).
struct PngPixels {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{nullptr, cairo_surface_destroy};
  std::uint32_t at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    return reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] | 0xff000000u;
  }
};

PngPixels read_png(const std::filesystem::path& path) {
  PngPixels image;
  image.surface.reset(cairo_image_surface_create_from_png(path.c_str()));
  EXPECT_EQ(cairo_surface_status(image.surface.get()), CAIRO_STATUS_SUCCESS);
  return image;
}

TEST(RenderCanvas, ImagesArePlacedOnTheirWorldRectangleInBothBackEnds) {
  // A 2x2 raster (red, green / blue, white from the top) on the left half of a 2:1 view.
  Scene scene;
  scene.view = {0, 0, 2, 1};
  scene.width = 200;
  scene.height = 100;
  scene.background = {0, 0, 0};
  scene.items.push_back(render::Image{{0, 0}, {1, 1}, 2, 2, {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}}});
  const auto path = test::temp_dir("canvas_image") / "image.png";
  write_png(scene, path.string());
  const PngPixels image = read_png(path);
  EXPECT_EQ(image.at(20, 20), 0xffff0000u);
  EXPECT_EQ(image.at(80, 20), 0xff00ff00u);
  EXPECT_EQ(image.at(20, 80), 0xff0000ffu);
  EXPECT_EQ(image.at(80, 80), 0xffffffffu);
  EXPECT_EQ(image.at(150, 50), 0xff000000u);  // the right half is background
  // SVG: an <image> over the same pixel rectangle with the raster as a base64 PNG (whose
  // signature bytes 89 50 4E 47 0D 0A 1A 0A encode as "iVBORw0KGgo").
  const std::string svg = to_svg(scene);
  EXPECT_NE(svg.find("<image x=\"0\" y=\"0\" width=\"100\" height=\"100\""), std::string::npos) << svg.substr(0, 400);
  EXPECT_NE(svg.find("href=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);
  // A raster whose pixel count does not match its size is refused, like any bad item.
  scene.items.push_back(render::Image{{0, 0}, {1, 1}, 3, 2, {{0, 0, 0}}});
  EXPECT_THROW(to_svg(scene), std::invalid_argument);
}

TEST(RenderCanvas, PngPixelsShowTheFilledSquare) {
  Scene scene;
  scene.view = {0, 0, 2, 1};
  scene.width = 200;
  scene.height = 100;
  scene.items.push_back(Polygon{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, solid({255, 0, 0})});
  const auto path = test::temp_dir("canvas_pixels") / "square.png";
  write_png(scene, path.string());
  const PngPixels image = read_png(path);
  ASSERT_EQ(cairo_image_surface_get_width(image.surface.get()), 200);
  ASSERT_EQ(cairo_image_surface_get_height(image.surface.get()), 100);
  for (int y : {1, 50, 98}) {
    EXPECT_EQ(image.at(2, y), 0xffff0000u);
    EXPECT_EQ(image.at(98, y), 0xffff0000u);  // the square's edge is at pixel 100
    EXPECT_EQ(image.at(101, y), 0xffffffffu);
    EXPECT_EQ(image.at(197, y), 0xffffffffu);
  }
}

TEST(RenderCanvas, PngArcDirectionAgreesWithSvg) {
  // A thick counterclockwise quarter arc from 0 to 90 degrees covers the point at 45 degrees,
  // not the one at -45 degrees (which a clockwise arc would cover).
  Scene scene;
  scene.view = {-1, -1, 1, 1};
  scene.width = scene.height = 200;
  Style thick;
  thick.stroke = {0, 0, 0};
  thick.stroke_width = 10;
  scene.items.push_back(Arc{{0, 0}, 0.8, 0.0, kPi / 2, thick});
  const auto path = test::temp_dir("canvas_arc") / "arc.png";
  write_png(scene, path.string());
  const PngPixels image = read_png(path);
  auto pixel_at_angle = [&](double angle) {
    const Vec2 p = to_pixel(scene, 0.8 * Vec2(std::cos(angle), std::sin(angle)));
    return image.at(int(p.x()), int(p.y()));
  };
  EXPECT_EQ(pixel_at_angle(kPi / 4), 0xff000000u);
  EXPECT_EQ(pixel_at_angle(-kPi / 4), 0xffffffffu);
  EXPECT_EQ(pixel_at_angle(kPi), 0xffffffffu);
}

TEST(RenderCanvas, TextWidthGrowsWithLengthAndSize) {
  const double w = text_width("1e-10", 12);
  EXPECT_GT(w, 12.0);
  EXPECT_LT(w, 60.0);
  EXPECT_NEAR(text_width("1e-10", 24), 2 * w, 0.1 * w);
  EXPECT_GT(text_width("1e-100", 12), w);
  EXPECT_EQ(text_width("", 12), 0.0);
}

TEST(RenderCanvas, CategoricalPaletteIsDistinctAndWraps) {
  std::set<Rgb> seen;
  for (int i = 0; i < 10; ++i) seen.insert(categorical_color(i));
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(categorical_color(10), categorical_color(0));
  EXPECT_EQ(categorical_color(-1), categorical_color(9));
}

double luminance(const Rgb& c) {
  auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c[0]) + 0.7152 * linear(c[1]) + 0.0722 * linear(c[2]);
}

TEST(RenderCanvas, SequentialRampIsViridisAndGetsLighter) {
  EXPECT_EQ(sequential_color(0.0), (Rgb{0x44, 0x01, 0x54}));
  EXPECT_EQ(sequential_color(1.0), (Rgb{0xfd, 0xe7, 0x25}));
  EXPECT_EQ(sequential_color(-3.0), sequential_color(0.0));
  EXPECT_EQ(sequential_color(7.0), sequential_color(1.0));
  EXPECT_EQ(sequential_color(std::nan("")), sequential_color(0.0));
  for (int i = 1; i <= 100; ++i)
    EXPECT_GT(luminance(sequential_color(i / 100.0)), luminance(sequential_color((i - 1) / 100.0))) << i;
}

}  // namespace
}  // namespace erlangen::render
