#include "erlangen/render/canvas.hpp"

#include "erlangen/core/error.hpp"

#include <cairo.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace erlangen::render {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";
// DejaVu Sans metrics in em units, for the baseline offsets both back-ends apply themselves
// (SVG's dominant-baseline is rendered inconsistently across viewers).
constexpr double kCapHeight = 0.729;
constexpr double kDescent = 0.236;
// cairo's image surfaces are limited to 32767 pixels a side.
constexpr int kMaxPixels = 32767;

// The uniform world-to-pixel map: pixel = offset + scale * (x - x_min, y_max - y).
struct PixelMap {
  double scale, offset_x, offset_y, x_min, y_max;
  Vec2 operator()(const Vec2& w) const {
    return {offset_x + scale * (w.x() - x_min), offset_y + scale * (y_max - w.y())};
  }
};

PixelMap pixel_map(const Scene& scene) {
  const ViewBox& v = scene.view;
  if (scene.width <= 0 || scene.height <= 0 || scene.width > kMaxPixels || scene.height > kMaxPixels)
    throw std::invalid_argument("scene size " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                                " is not in 1..32767 pixels");
  const double w = v.x_max - v.x_min, h = v.y_max - v.y_min;
  if (!std::isfinite(w) || !std::isfinite(h) || w <= 0 || h <= 0)
    throw std::invalid_argument("scene view box is empty or not finite");
  const double s = std::min(scene.width / w, scene.height / h);
  return {s, 0.5 * (scene.width - s * w), 0.5 * (scene.height - s * h), v.x_min, v.y_max};
}

// Both back-ends refuse the same bad items up front rather than drawing something else.
bool finite_style(const Style& s) {
  return std::isfinite(s.stroke_width) && s.stroke_width >= 0 && std::isfinite(s.opacity) &&
         std::all_of(s.dash.begin(), s.dash.end(), [](double d) { return std::isfinite(d) && d >= 0; });
}
bool finite_points(const std::vector<Vec2>& points) {
  return std::all_of(points.begin(), points.end(), [](const Vec2& p) { return p.allFinite(); });
}
bool valid(const Polyline& p) { return finite_points(p.points) && finite_style(p.style); }
bool valid(const Polygon& p) { return finite_points(p.points) && finite_style(p.style); }
bool valid(const Circle& c) {
  return c.center.allFinite() && std::isfinite(c.radius) && c.radius >= 0 && finite_style(c.style);
}
bool valid(const Arc& a) {
  return a.center.allFinite() && std::isfinite(a.radius) && a.radius >= 0 && std::isfinite(a.start_angle) &&
         std::isfinite(a.end_angle) && finite_style(a.style);
}
bool valid(const Image& i) {
  return i.min.allFinite() && i.max.allFinite() && i.max.x() > i.min.x() && i.max.y() > i.min.y() && i.width > 0 &&
         i.height > 0 && i.width <= kMaxPixels && i.height <= kMaxPixels &&
         i.pixels.size() == std::size_t(i.width) * std::size_t(i.height);
}
bool valid(const Text& t) {
  return t.position.allFinite() && std::isfinite(t.size) && t.size > 0 && std::isfinite(t.rotation);
}

// The pixel map of a scene whose items are all drawable.
PixelMap checked_pixel_map(const Scene& scene) {
  const PixelMap map = pixel_map(scene);
  for (std::size_t i = 0; i < scene.items.size(); ++i)
    if (!std::visit([](const auto& x) { return valid(x); }, scene.items[i]))
      throw std::invalid_argument("scene item " + std::to_string(i) +
                                  " has a non-finite coordinate or a negative size");
  return map;
}

// Signed sweep of an arc, clamped to one full turn.
double arc_sweep(const Arc& a) {
  const double turn = 2 * std::numbers::pi;
  return std::clamp(a.end_angle - a.start_angle, -turn, turn);
}

double baseline_offset(TextBaseline b, double size) {
  switch (b) {
    case TextBaseline::Baseline: return 0.0;
    case TextBaseline::Middle: return 0.5 * kCapHeight * size;
    case TextBaseline::Top: return kCapHeight * size;
    case TextBaseline::Bottom: return -kDescent * size;
  }
  return 0.0;
}

double anchor_fraction(TextAnchor a) {
  switch (a) {
    case TextAnchor::Start: return 0.0;
    case TextAnchor::Middle: return 0.5;
    case TextAnchor::End: return 1.0;
  }
  return 0.0;
}

// Pixel position of the text's baseline at its anchor: the anchor moved across the (rotated)
// text direction by the baseline offset.
Vec2 text_origin(const Text& t, const PixelMap& map) {
  const double r = t.rotation * std::numbers::pi / 180.0;
  const Vec2 down(std::sin(r), std::cos(r));  // pixel y points down
  return map(t.position) + baseline_offset(t.baseline, t.size) * down;
}

// ---------------------------------------------------------------------------------------------
// SVG

// Fixed 3 decimals with trailing zeros removed: exact enough for pixels and stable for diffs.
std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
  if (ec != std::errc()) return "0";
  std::string s(buf, end);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string hex(const Rgb& c) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s = "#";
  for (std::uint8_t v : c) {
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Appends the pieces in order; also keeps GCC 12 quiet (its -Wrestrict misfires on
// `"literal" + std::string`).
template <typename... Pieces>
void put(std::string& out, const Pieces&... pieces) {
  (out.append(pieces), ...);
}

void put_style(std::string& out, const Style& s) {
  const double opacity = std::clamp(s.opacity, 0.0, 1.0);
  if (s.filled) {
    put(out, " fill=\"", hex(s.fill), "\"");
    if (opacity < 1) put(out, " fill-opacity=\"", num(opacity), "\"");
  } else {
    put(out, " fill=\"none\"");
  }
  if (s.stroke_width > 0) {
    put(out, " stroke=\"", hex(s.stroke), "\" stroke-width=\"", num(s.stroke_width), "\"");
    if (opacity < 1) put(out, " stroke-opacity=\"", num(opacity), "\"");
    if (!s.dash.empty()) {
      put(out, " stroke-dasharray=\"");
      for (std::size_t i = 0; i < s.dash.size(); ++i) put(out, i ? "," : "", num(s.dash[i]));
      put(out, "\"");
    }
  } else {
    put(out, " stroke=\"none\"");
  }
}

void put_points(std::string& out, const std::vector<Vec2>& points, const PixelMap& map) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = map(points[i]);
    put(out, i ? " " : "", num(p.x()), ",", num(p.y()));
  }
}

void svg_item(std::string& out, const Polyline& p, const PixelMap& map) {
  put(out, "<polyline points=\"");
  put_points(out, p.points, map);
  put(out, "\"");
  put_style(out, p.style);
  put(out, "/>\n");
}

void svg_item(std::string& out, const Polygon& p, const PixelMap& map) {
  put(out, "<polygon points=\"");
  put_points(out, p.points, map);
  put(out, "\"");
  put_style(out, p.style);
  put(out, "/>\n");
}

void svg_item(std::string& out, const Circle& c, const PixelMap& map) {
  const Vec2 p = map(c.center);
  put(out, "<circle cx=\"", num(p.x()), "\" cy=\"", num(p.y()), "\" r=\"", num(map.scale * c.radius), "\"");
  put_style(out, c.style);
  put(out, "/>\n");
}

// Pieces of at most a quarter turn, so neither SVG's large-arc flag nor a full circle (equal
// end points) is ever ambiguous.
void svg_item(std::string& out, const Arc& a, const PixelMap& map) {
  const double sweep = arc_sweep(a);
  const int pieces = std::max(1, int(std::ceil(std::abs(sweep) / (0.5 * std::numbers::pi) - 1e-9)));
  auto at = [&](double angle) { return map(a.center + a.radius * Vec2(std::cos(angle), std::sin(angle))); };
  const Vec2 p0 = at(a.start_angle);
  const std::string r = num(map.scale * a.radius);
  // Counterclockwise in the world (y up) is counterclockwise on the page, which in SVG's
  // y-down frame is the negative-angle direction: sweep-flag 0.
  const char* flag = sweep > 0 ? " 0 0 0 " : " 0 0 1 ";
  put(out, "<path d=\"M", num(p0.x()), ",", num(p0.y()));
  if (sweep != 0)
    for (int k = 1; k <= pieces; ++k) {
      const Vec2 p = at(a.start_angle + sweep * k / pieces);
      put(out, " A", r, ",", r, flag, num(p.x()), ",", num(p.y()));
    }
  put(out, "\"");
  put_style(out, a.style);
  put(out, "/>\n");
}

std::string png_base64(const Image& image);  // below, with the cairo back-end

void svg_item(std::string& out, const Image& i, const PixelMap& map) {
  const Vec2 top_left = map(Vec2(i.min.x(), i.max.y())), bottom_right = map(Vec2(i.max.x(), i.min.y()));
  put(out, "<image x=\"", num(top_left.x()), "\" y=\"", num(top_left.y()), "\" width=\"",
      num(bottom_right.x() - top_left.x()), "\" height=\"", num(bottom_right.y() - top_left.y()),
      "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"data:image/png;base64,",
      png_base64(i), "\"/>\n");
}

void svg_item(std::string& out, const Text& t, const PixelMap& map) {
  static constexpr const char* anchors[] = {"start", "middle", "end"};
  const Vec2 o = text_origin(t, map);
  put(out, "<text x=\"", num(o.x()), "\" y=\"", num(o.y()), "\" font-family=\"", kFontFamily,
      ", sans-serif\" font-size=\"", num(t.size), "\"");
  if (t.bold) put(out, " font-weight=\"bold\"");
  if (t.anchor != TextAnchor::Start) put(out, " text-anchor=\"", anchors[int(t.anchor)], "\"");
  put(out, " fill=\"", hex(t.color), "\"");
  if (t.rotation != 0) put(out, " transform=\"rotate(", num(-t.rotation), " ", num(o.x()), " ", num(o.y()), ")\"");
  put(out, ">", escape_xml(t.text), "</text>\n");
}

// ---------------------------------------------------------------------------------------------
// cairo

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void set_source(cairo_t* cr, const Rgb& c, double opacity) {
  cairo_set_source_rgba(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, opacity);
}

// Fills and strokes the current path as SVG would: fill first, stroke on top.
void paint_path(cairo_t* cr, const Style& s) {
  const double opacity = std::clamp(s.opacity, 0.0, 1.0);
  if (s.filled) {
    set_source(cr, s.fill, opacity);
    cairo_fill_preserve(cr);
  }
  if (s.stroke_width > 0) {
    set_source(cr, s.stroke, opacity);
    cairo_set_line_width(cr, s.stroke_width);
    cairo_set_dash(cr, s.dash.data(), int(s.dash.size()), 0.0);
    cairo_stroke_preserve(cr);
  }
  cairo_new_path(cr);
}

void trace(cairo_t* cr, const std::vector<Vec2>& points, const PixelMap& map) {
  cairo_new_path(cr);
  for (const Vec2& w : points) {
    const Vec2 p = map(w);
    cairo_line_to(cr, p.x(), p.y());  // the first line_to acts as move_to
  }
}

void cairo_item(cairo_t* cr, const Polyline& p, const PixelMap& map) {
  trace(cr, p.points, map);
  paint_path(cr, p.style);
}

void cairo_item(cairo_t* cr, const Polygon& p, const PixelMap& map) {
  trace(cr, p.points, map);
  if (!p.points.empty()) cairo_close_path(cr);
  paint_path(cr, p.style);
}

void cairo_item(cairo_t* cr, const Circle& c, const PixelMap& map) {
  const Vec2 p = map(c.center);
  cairo_new_path(cr);
  cairo_arc(cr, p.x(), p.y(), map.scale * c.radius, 0.0, 2 * std::numbers::pi);
  cairo_close_path(cr);
  paint_path(cr, c.style);
}

void cairo_item(cairo_t* cr, const Arc& a, const PixelMap& map) {
  const double sweep = arc_sweep(a);
  const Vec2 c = map(a.center);
  const double r = map.scale * a.radius;
  cairo_new_path(cr);
  // World angle t is pixel angle -t (y flips); cairo's positive direction is the page's
  // clockwise one.
  if (sweep > 0) cairo_arc_negative(cr, c.x(), c.y(), r, -a.start_angle, -a.start_angle - sweep);
  else if (sweep < 0) cairo_arc(cr, c.x(), c.y(), r, -a.start_angle, -a.start_angle - sweep);
  paint_path(cr, a.style);
}

// The image as a cairo surface (opaque ARGB32).
SurfacePtr image_surface(const Image& image) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height), cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), "creating an image");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const Rgb& c = image.pixels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
      row[x] = 0xff000000u | (std::uint32_t(c[0]) << 16) | (std::uint32_t(c[1]) << 8) | std::uint32_t(c[2]);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

std::string png_base64(const Image& image) {
  const SurfacePtr surface = image_surface(image);
  std::string png;
  auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  check(cairo_surface_write_to_png_stream(surface.get(), append, &png), "encoding an image");
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((png.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < png.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, png.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? std::uint8_t(png[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

void cairo_item(cairo_t* cr, const Image& i, const PixelMap& map) {
  const SurfacePtr surface = image_surface(i);
  const Vec2 top_left = map(Vec2(i.min.x(), i.max.y())), bottom_right = map(Vec2(i.max.x(), i.min.y()));
  cairo_save(cr);
  cairo_translate(cr, top_left.x(), top_left.y());
  cairo_scale(cr, (bottom_right.x() - top_left.x()) / i.width, (bottom_right.y() - top_left.y()) / i.height);
  cairo_set_source_surface(cr, surface.get(), 0, 0);
  // Pixels stay pixels when scaled (as image-rendering: pixelated in the SVG).
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
}

void cairo_item(cairo_t* cr, const Text& t, const PixelMap& map) {
  if (t.text.empty()) return;
  const Vec2 o = text_origin(t, map);
  cairo_save(cr);
  set_font(cr, t.size, t.bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.text.c_str(), &e);
  cairo_translate(cr, o.x(), o.y());
  cairo_rotate(cr, -t.rotation * std::numbers::pi / 180.0);
  cairo_move_to(cr, -anchor_fraction(t.anchor) * e.x_advance, 0.0);
  set_source(cr, t.color, 1.0);
  cairo_show_text(cr, t.text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
}

}  // namespace

Vec2 to_pixel(const Scene& scene, const Vec2& world) { return pixel_map(scene)(world); }

double pixels_per_unit(const Scene& scene) { return pixel_map(scene).scale; }

double text_width(const std::string& text, double size, bool bold) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1), cairo_surface_destroy);
  ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
  set_font(cr.get(), size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr.get(), text.c_str(), &e);
  check(cairo_status(cr.get()), "measuring text");
  return e.x_advance;
}

std::string to_svg(const Scene& scene) {
  const PixelMap map = checked_pixel_map(scene);
  const std::string w = std::to_string(scene.width), h = std::to_string(scene.height);
  std::string out;
  put(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"", w, "\" height=\"", h, "\" viewBox=\"0 0 ", w, " ", h,
      "\">\n");
  put(out, "<rect width=\"", w, "\" height=\"", h, "\" fill=\"", hex(scene.background), "\"/>\n");
  put(out, "<g stroke-linejoin=\"round\">\n");
  for (const Item& item : scene.items) std::visit([&](const auto& x) { svg_item(out, x, map); }, item);
  put(out, "</g>\n</svg>\n");
  return out;
}

void write_svg(const Scene& scene, const std::string& path) {
  const std::string svg = to_svg(scene);
  std::ofstream file(path, std::ios::binary);
  if (!file) throw InputError(location_prefix(path) + "cannot open for writing (" + std::strerror(errno) + ")");
  file << svg;
  file.close();
  if (!file) throw InputError(location_prefix(path) + "writing the SVG file failed");
}

void write_png(const Scene& scene, const std::string& path) {
  const PixelMap map = checked_pixel_map(scene);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, scene.width, scene.height), cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), "creating the image");
  ContextPtr context(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = context.get();
  set_source(cr, scene.background, 1.0);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (const Item& item : scene.items) std::visit([&](const auto& x) { cairo_item(cr, x, map); }, item);
  check(cairo_status(cr), "drawing");
  cairo_surface_flush(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(location_prefix(path) + "cannot write the PNG file (" + cairo_status_to_string(status) + ")");
}

Rgb categorical_color(int i) {
  static constexpr Rgb palette[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
                                    {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  constexpr int n = int(std::size(palette));
  return palette[((i % n) + n) % n];
}

Style tile_style(std::size_t t) {
  Style style;
  style.filled = true;
  style.fill = t == 0 ? Rgb{250, 250, 250} : categorical_color(int(t % 10));
  style.opacity = t == 0 ? 1.0 : 0.55;
  style.stroke = {40, 40, 40};
  style.stroke_width = t == 0 ? 2.5 : 0.6;
  return style;
}

Rgb sequential_color(double t) {
  // viridis at t = 0, 1/8, ..., 1
  static constexpr Rgb ramp[] = {{0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b},
                                 {0x2c, 0x72, 0x8e}, {0x21, 0x90, 0x8c}, {0x27, 0xad, 0x81},
                                 {0x5d, 0xc8, 0x63}, {0xaa, 0xdc, 0x32}, {0xfd, 0xe7, 0x25}};
  constexpr int segments = int(std::size(ramp)) - 1;
  if (!(t >= 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double u = t * segments;
  const int k = std::min(int(u), segments - 1);
  const double f = u - k;
  Rgb c;
  for (int j = 0; j < 3; ++j) c[j] = std::uint8_t(std::lround(ramp[k][j] + f * (ramp[k + 1][j] - ramp[k][j])));
  return c;
}

}  // namespace erlangen::render
