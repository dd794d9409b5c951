// A small retained-mode 2D scene with two back-ends: SVG written as text by our own code (exact,
// diffable) and PNG rasterized with cairo. Both walk the same item list through the same
// world-to-pixel map, so the two files always show the same drawing.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace erlangen::render {

// The same type as `Color` in io/write_mesh.hpp, so palette colours go straight into mesh
// attributes (vertex and face colours).
using Rgb = std::array<std::uint8_t, 3>;

using Vec2 = Eigen::Vector2d;  // world coordinates, y up

struct Style {
  Rgb stroke = {0, 0, 0};
  Rgb fill = {255, 255, 255};
  double stroke_width = 1.0;  // pixels, independent of the view-box scale; 0 draws no outline
  double opacity = 1.0;       // 0..1, applied to stroke and fill separately
  bool filled = false;        // fill the (implicitly closed) shape with `fill`
  std::vector<double> dash;   // on/off lengths in pixels; empty = solid
};

// Open chain of segments (filling it closes it implicitly).
struct Polyline {
  std::vector<Vec2> points;
  Style style;
};

// Closed chain.
struct Polygon {
  std::vector<Vec2> points;
  Style style;
};

struct Circle {
  Vec2 center = Vec2::Zero();
  double radius = 1.0;  // world units
  Style style;
};

// Circular arc from start_angle to end_angle (radians, measured counterclockwise from +x in
// world coordinates). It runs counterclockwise when end_angle > start_angle and clockwise
// otherwise; sweeps beyond one full turn are clamped to a full circle. Filling closes it with
// the chord.
struct Arc {
  Vec2 center = Vec2::Zero();
  double radius = 1.0;  // world units
  double start_angle = 0.0;
  double end_angle = 0.0;
  Style style;
};

// Where the text's position sits: along the text direction (Start/Middle/End), and across it
// (on the baseline, or at the middle or top of the capitals, or at the bottom of descenders).
enum class TextAnchor { Start, Middle, End };
enum class TextBaseline { Baseline, Middle, Top, Bottom };

struct Text {
  Vec2 position = Vec2::Zero();  // world coordinates of the anchor point
  std::string text;              // UTF-8
  double size = 12.0;            // font size in pixels
  TextAnchor anchor = TextAnchor::Start;
  TextBaseline baseline = TextBaseline::Baseline;
  Rgb color = {0, 0, 0};
  double rotation = 0.0;  // degrees, counterclockwise as seen on the page
  bool bold = false;
};

// An opaque raster covering the world rectangle [min, max], row 0 at the top (y = max.y); for
// figures whose vector form would be too large (a shaded surface of a million faces). SVG embeds
// it as a PNG data URI.
struct Image {
  Vec2 min = Vec2::Zero(), max = Vec2::Ones();
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // width * height, row by row
};

using Item = std::variant<Polyline, Polygon, Circle, Arc, Text, Image>;

// The rectangle of world coordinates shown in the image.
struct ViewBox {
  double x_min = 0.0, y_min = 0.0, x_max = 1.0, y_max = 1.0;
};

// Items are drawn in order, later ones on top. The view box is scaled uniformly (circles stay
// round) to fit the image and centred in it; when the aspect ratios agree, its corners land on
// the image corners.
struct Scene {
  ViewBox view;
  int width = 800, height = 600;  // pixels
  Rgb background = {255, 255, 255};
  std::vector<Item> items;
};

// The world-to-pixel map of `scene`: pixel x to the right, pixel y down, origin at the top-left
// corner of the image. \throw std::invalid_argument for a non-positive image size or an empty
// or non-finite view box.
Vec2 to_pixel(const Scene& scene, const Vec2& world);
double pixels_per_unit(const Scene& scene);

// Width in pixels of `text` set at `size` pixels in the font both back-ends use (DejaVu Sans),
// as cairo measures it; for layout.
double text_width(const std::string& text, double size, bool bold = false);

// The scene as a standalone SVG document (no XML declaration), pixel coordinates, 3 decimals.
// \throw std::invalid_argument as to_pixel, or for an item with a non-finite coordinate, a
// negative radius or stroke width, or a non-positive text size.
std::string to_svg(const Scene& scene);

// \throw InputError naming `path` when the file cannot be written; std::invalid_argument as
// to_svg.
void write_svg(const Scene& scene, const std::string& path);
void write_png(const Scene& scene, const std::string& path);

// A fixed 10-colour qualitative palette (Tableau 10); i wraps around, negative i too.
Rgb categorical_color(int i);
// The style of tile t of a tiling figure: tile 0 (the domain itself) near white with a heavy
// outline, the others in categorical colours, translucent, thin outlines.
Style tile_style(std::size_t t);

// Viridis, a perceptually uniform ramp from dark purple (t = 0) to yellow (t = 1), interpolated
// between 9 control points; t is clamped to [0, 1] and NaN gives the t = 0 colour.
Rgb sequential_color(double t);

}  // namespace erlangen::render
