#include "erlangen/render/line_plot.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace erlangen::render {
namespace {

constexpr double kTitleSize = 16, kLabelSize = 14, kTickSize = 12, kLegendSize = 12;
constexpr double kPad = 12;          // outer margin
constexpr double kTickLength = 5;    // outward
constexpr double kTickGap = 4;       // between tick and its label
constexpr double kLegendInset = 10;  // legend box from the plot frame
constexpr double kLegendRow = 20, kLegendSample = 28;
constexpr double kMarkerRadius = 3;
constexpr Rgb kBlack = {0, 0, 0}, kGrid = {225, 225, 225}, kLegendFrame = {170, 170, 170};

std::string format_fixed(double v, int decimals) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s = ec == std::errc() ? std::string(buf, end) : "?";
  if (s.find_first_not_of("-0.") == std::string::npos) s = decimals > 0 ? "0." + std::string(decimals, '0') : "0";
  return s;
}

// One axis: its range in plotted units (log10 of the data on a log axis) and its ticks.
struct Axis {
  bool log = false;
  double lo = 0, hi = 1;
  std::vector<double> major;  // plotted units
  std::vector<std::string> labels;
  std::vector<double> minor;  // plotted units, unlabelled
};

Axis make_axis(double lo, double hi, bool log, int target) {
  Axis a;
  a.log = log;
  if (!(lo <= hi)) lo = 0, hi = 1;  // no data
  if (log) {
    a.lo = std::floor(lo);
    a.hi = std::ceil(hi);
    if (a.hi <= a.lo) a.hi = a.lo + 1;
    for (double p : log_ticks(std::pow(10.0, a.lo), std::pow(10.0, a.hi), target + 2)) {
      a.major.push_back(std::round(std::log10(p)));
      a.labels.push_back(log_tick_label(p));
    }
    // Minor ticks at 2..9 x 10^k only when every decade is labelled and there are few of them.
    const bool every_decade = a.major.size() >= 2 && a.major[1] - a.major[0] == 1;
    if (every_decade && a.hi - a.lo <= 6)
      for (double k = a.lo; k < a.hi; ++k)
        for (int m = 2; m <= 9; ++m) a.minor.push_back(k + std::log10(double(m)));
    return a;
  }
  if (hi - lo <= std::abs(hi) * 1e-12) {  // one value: a unit-ish window around it
    const double half = lo == 0 ? 0.5 : 0.1 * std::abs(lo);
    lo -= half, hi += half;
  }
  const double margin = 0.04 * (hi - lo);  // keep points and markers off the frame
  a.lo = lo - margin;
  a.hi = hi + margin;
  a.major = linear_ticks(a.lo, a.hi, target);
  const double step = a.major.size() >= 2 ? a.major[1] - a.major[0] : a.hi - a.lo;
  for (double v : a.major) a.labels.push_back(linear_tick_label(v, step));
  return a;
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// The series' points in plotted units, split into runs at skipped points.
std::vector<std::vector<Vec2>> plotted_runs(const Series& s, const PlotOptions& o) {
  std::vector<std::vector<Vec2>> runs(1);
  for (std::size_t i = 0; i < s.y.size(); ++i) {
    const double x = s.x.empty() ? double(i) : s.x[i], y = s.y[i];
    if (!usable(x, o.log_x) || !usable(y, o.log_y)) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().emplace_back(o.log_x ? std::log10(x) : x, o.log_y ? std::log10(y) : y);
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

struct Rect {
  double left, top, right, bottom;  // pixels, y down
  bool contains(const Vec2& p) const { return p.x() >= left && p.x() <= right && p.y() >= top && p.y() <= bottom; }
};

// The legend corner covering the fewest plotted points (lines sampled every few pixels);
// ties go to the earlier corner in TopRight, TopLeft, BottomLeft, BottomRight.
LegendPlacement best_corner(const std::vector<Rect>& boxes, const std::vector<std::vector<Vec2>>& pixel_runs) {
  std::vector<long> hits(boxes.size(), 0);
  auto count = [&](const Vec2& p) {
    for (std::size_t k = 0; k < boxes.size(); ++k) hits[k] += boxes[k].contains(p);
  };
  for (const auto& run : pixel_runs) {
    if (!run.empty()) count(run.front());
    for (std::size_t i = 1; i < run.size(); ++i) {
      const int samples = std::min(200, std::max(1, int((run[i] - run[i - 1]).norm() / 3)));
      for (int j = 1; j <= samples; ++j) count(run[i - 1] + (run[i] - run[i - 1]) * (double(j) / samples));
    }
  }
  const std::size_t best = std::size_t(std::min_element(hits.begin(), hits.end()) - hits.begin());
  static constexpr LegendPlacement order[] = {LegendPlacement::TopRight, LegendPlacement::TopLeft,
                                              LegendPlacement::BottomLeft, LegendPlacement::BottomRight};
  return order[best];
}

Style line_style(const Rgb& color, double width) {
  Style s;
  s.stroke = color;
  s.stroke_width = width;
  return s;
}

Style dot_style(const Rgb& color) {
  Style s;
  s.fill = color;
  s.filled = true;
  s.stroke_width = 0;
  return s;
}

// Items moved by an affine map with uniform scale and no rotation: world -> world.
struct Placement {
  double scale, dx, dy;
  Vec2 operator()(const Vec2& p) const { return {dx + scale * p.x(), dy + scale * p.y()}; }
};

void place(Polyline& p, const Placement& m) {
  for (Vec2& v : p.points) v = m(v);
}
void place(Polygon& p, const Placement& m) {
  for (Vec2& v : p.points) v = m(v);
}
void place(Circle& c, const Placement& m) { c.center = m(c.center), c.radius *= m.scale; }
void place(Arc& a, const Placement& m) { a.center = m(a.center), a.radius *= m.scale; }
void place(Text& t, const Placement& m) { t.position = m(t.position); }           // size is in pixels
void place(Image& i, const Placement& m) { i.min = m(i.min), i.max = m(i.max); }  // a uniform scale keeps min < max

}  // namespace

std::vector<double> linear_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {};
  if (hi == lo) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  const double eps = 1e-9;  // tolerance, in steps, for ends that are multiples of the step
  const double first = std::ceil(lo / step - eps), last = std::floor(hi / step + eps);
  // A range too narrow for its magnitude (ticks not evenly representable, labels not
  // distinguishable in 11 digits) or overflowing: no ticks.
  if (!std::isfinite(step) || !(step > 0) || !(last - first < 1000) ||
      step < 1e-10 * std::max(std::abs(lo), std::abs(hi)))
    return {};
  std::vector<double> ticks;
  for (double k = first; k <= last; ++k) ticks.push_back(k == 0 ? 0.0 : k * step);  // no running sum: no drift
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi, int max_ticks) {
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi)) return {};
  const long first = long(std::ceil(std::log10(lo) - 1e-9)), last = long(std::floor(std::log10(hi) + 1e-9));
  long k = 1;  // every k-th decade
  auto count = [&](long step) {
    const long a = long(std::ceil(double(first) / step)), b = long(std::floor(double(last) / step));
    return b - a + 1;
  };
  while (count(k) > std::max(1, max_ticks)) ++k;
  std::vector<double> ticks;
  for (long e = long(std::ceil(double(first) / k)) * k; e <= last; e += k)
    // strtod of "1eE" is the double nearest 10^E (pow need not be); it does not throw on
    // underflow, unlike stod.
    ticks.push_back(std::strtod(("1e" + std::to_string(e)).c_str(), nullptr));
  return ticks;
}

std::string linear_tick_label(double value, double step) {
  if (std::abs(value) < std::abs(step) * 1e-6) value = 0;
  const double big = std::max(std::abs(value), std::abs(step));
  if (big >= 1e6 || (step != 0 && std::abs(step) < 1e-5)) {
    // Enough significant digits to tell neighbours apart: 1000002 at step 2, 1.5e7 at 5e6.
    const int digits = step != 0 ? int(std::floor(std::log10(big)) - std::floor(std::log10(std::abs(step)))) + 1 : 4;
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, std::clamp(digits, 1, 17));
    std::string s = ec == std::errc() ? std::string(buf, end) : "?";
    // "1.5e+07" -> "1.5e7", "2e-06" -> "2e-6", like the log-axis labels
    if (const auto e = s.find('e'); e != std::string::npos) {
      const bool negative = s[e + 1] == '-';
      std::string exponent = s.substr(e + 2);
      exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
      s = s.substr(0, e) + (negative ? "e-" : "e") + exponent;
    }
    return s;
  }
  const int decimals = step > 0 ? std::max(0, int(-std::floor(std::log10(step) + 1e-9))) : 0;
  return format_fixed(value, decimals);
}

std::string log_tick_label(double power_of_ten) {
  const long e = std::lround(std::log10(power_of_ten));
  if (e >= 0 && e <= 2) return format_fixed(power_of_ten, 0);
  if (e < 0 && e >= -2) return format_fixed(power_of_ten, int(-e));
  return "1e" + std::to_string(e);
}

Scene line_plot(const std::vector<Series>& series, const PlotOptions& o) {
  if (o.width < 200 || o.height < 150)
    throw std::invalid_argument("line_plot: size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                " is below the 200x150 minimum");
  for (const Series& s : series)
    if (!s.x.empty() && s.x.size() != s.y.size())
      throw std::invalid_argument("line_plot: series '" + s.label + "' has " + std::to_string(s.x.size()) +
                                  " x values but " + std::to_string(s.y.size()) + " y values");

  std::vector<std::vector<std::vector<Vec2>>> runs;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const Series& s : series) {
    runs.push_back(plotted_runs(s, o));
    for (const auto& run : runs.back())
      for (const Vec2& p : run) {
        x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
        y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
      }
  }
  const double W = o.width, H = o.height;
  const Axis ax = make_axis(x_lo, x_hi, o.log_x, std::max(3, int(W / 110)));
  const Axis ay = make_axis(y_lo, y_hi, o.log_y, std::max(3, int(H / 70)));

  // Margins from the text they hold; the frame sits on pixel centres so 1 px lines stay crisp.
  double y_label_width = 0;
  for (const std::string& l : ay.labels) y_label_width = std::max(y_label_width, text_width(l, kTickSize));
  const double last_x_label = ax.labels.empty() ? 0 : text_width(ax.labels.back(), kTickSize);
  const double left =
      std::round(kPad + (o.y_label.empty() ? 0 : kLabelSize + 8) + y_label_width + kTickGap + kTickLength) + 0.5;
  const double right = std::round(W - std::max(kPad + 8, 0.5 * last_x_label + kPad)) + 0.5;
  const double top = std::round(o.title.empty() ? kPad + 8 : kPad + kTitleSize + 14) + 0.5;
  const double bottom =
      std::round(H - (kPad + kTickLength + kTickGap + kTickSize + (o.x_label.empty() ? 0 : kLabelSize + 10))) + 0.5;

  // Pixel (y down) -> world (y up), and plotted units -> pixel.
  auto world = [&](double px, double py) { return Vec2(px, H - py); };
  auto px_of = [&](double u) { return left + (u - ax.lo) / (ax.hi - ax.lo) * (right - left); };
  auto py_of = [&](double v) { return bottom - (v - ay.lo) / (ay.hi - ay.lo) * (bottom - top); };
  auto snap = [](double p) { return std::round(p - 0.5) + 0.5; };

  Scene scene;
  scene.view = {0, 0, W, H};
  scene.width = o.width;
  scene.height = o.height;

  if (o.grid) {
    Style g = line_style(kGrid, 1);
    for (double u : ax.major)
      scene.items.push_back(Polyline{{world(snap(px_of(u)), top), world(snap(px_of(u)), bottom)}, g});
    for (double v : ay.major)
      scene.items.push_back(Polyline{{world(left, snap(py_of(v))), world(right, snap(py_of(v)))}, g});
  }

  std::vector<std::vector<Vec2>> pixel_runs;  // for legend placement
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    for (const auto& run : runs[i]) {
      std::vector<Vec2> pix, pts;
      for (const Vec2& p : run) {
        pix.emplace_back(px_of(p.x()), py_of(p.y()));
        pts.push_back(world(pix.back().x(), pix.back().y()));
      }
      if (s.line_width > 0 && pts.size() >= 2) scene.items.push_back(Polyline{pts, line_style(s.color, s.line_width)});
      if (s.markers)
        for (const Vec2& p : pts) scene.items.push_back(Circle{p, kMarkerRadius, dot_style(s.color)});
      pixel_runs.push_back(std::move(pix));
    }
  }

  // Frame, ticks, tick labels.
  scene.items.push_back(
      Polygon{{world(left, top), world(right, top), world(right, bottom), world(left, bottom)}, line_style(kBlack, 1)});
  const Style tick = line_style(kBlack, 1), minor_tick = line_style(kBlack, 0.75);
  for (std::size_t k = 0; k < ax.major.size(); ++k) {
    const double x = snap(px_of(ax.major[k]));
    scene.items.push_back(Polyline{{world(x, bottom), world(x, bottom + kTickLength)}, tick});
    scene.items.push_back(Text{world(x, bottom + kTickLength + kTickGap), ax.labels[k], kTickSize, TextAnchor::Middle,
                               TextBaseline::Top});
  }
  for (double u : ax.minor)
    scene.items.push_back(
        Polyline{{world(snap(px_of(u)), bottom), world(snap(px_of(u)), bottom + 0.6 * kTickLength)}, minor_tick});
  for (std::size_t k = 0; k < ay.major.size(); ++k) {
    const double y = snap(py_of(ay.major[k]));
    scene.items.push_back(Polyline{{world(left - kTickLength, y), world(left, y)}, tick});
    scene.items.push_back(
        Text{world(left - kTickLength - kTickGap, y), ay.labels[k], kTickSize, TextAnchor::End, TextBaseline::Middle});
  }
  for (double v : ay.minor)
    scene.items.push_back(
        Polyline{{world(left - 0.6 * kTickLength, snap(py_of(v))), world(left, snap(py_of(v)))}, minor_tick});

  // Axis labels and title, centred on the frame.
  if (!o.x_label.empty())
    scene.items.push_back(
        Text{world(0.5 * (left + right), H - kPad), o.x_label, kLabelSize, TextAnchor::Middle, TextBaseline::Bottom});
  if (!o.y_label.empty())
    scene.items.push_back(Text{world(kPad, 0.5 * (top + bottom)), o.y_label, kLabelSize, TextAnchor::Middle,
                               TextBaseline::Top, kBlack, 90.0});
  if (!o.title.empty())
    scene.items.push_back(Text{world(0.5 * (left + right), kPad), o.title, kTitleSize, TextAnchor::Middle,
                               TextBaseline::Top, kBlack, 0.0, true});

  // Legend.
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!series[i].label.empty()) entries.push_back(i);
  if (o.legend == LegendPlacement::None || entries.empty()) return scene;
  double text_w = 0;
  for (std::size_t i : entries) text_w = std::max(text_w, text_width(series[i].label, kLegendSize));
  const double box_w = 10 + kLegendSample + 8 + text_w + 10, box_h = 6 + kLegendRow * entries.size() + 2;
  auto box_at = [&](LegendPlacement p) {
    const bool at_right = p == LegendPlacement::TopRight || p == LegendPlacement::BottomRight;
    const bool at_top = p == LegendPlacement::TopRight || p == LegendPlacement::TopLeft;
    const double x0 = at_right ? right - kLegendInset - box_w : left + kLegendInset;
    const double y0 = at_top ? top + kLegendInset : bottom - kLegendInset - box_h;
    return Rect{x0, y0, x0 + box_w, y0 + box_h};
  };
  LegendPlacement where = o.legend;
  if (where == LegendPlacement::Best)
    where = best_corner({box_at(LegendPlacement::TopRight), box_at(LegendPlacement::TopLeft),
                         box_at(LegendPlacement::BottomLeft), box_at(LegendPlacement::BottomRight)},
                        pixel_runs);
  const Rect box = box_at(where);
  Style frame = line_style(kLegendFrame, 1);
  frame.filled = true;
  frame.opacity = 0.9;
  const double bl = snap(box.left), bt = snap(box.top), br = snap(box.right), bb = snap(box.bottom);
  scene.items.push_back(Polygon{{world(bl, bt), world(br, bt), world(br, bb), world(bl, bb)}, frame});
  for (std::size_t row = 0; row < entries.size(); ++row) {
    const Series& s = series[entries[row]];
    const double y = box.top + 6 + kLegendRow * (row + 0.5);
    const double x0 = box.left + 10, x1 = x0 + kLegendSample;
    if (s.line_width > 0)
      scene.items.push_back(Polyline{{world(x0, y), world(x1, y)}, line_style(s.color, s.line_width)});
    if (s.markers) scene.items.push_back(Circle{world(0.5 * (x0 + x1), y), kMarkerRadius, dot_style(s.color)});
    scene.items.push_back(Text{world(x1 + 8, y), s.label, kLegendSize, TextAnchor::Start, TextBaseline::Middle});
  }
  return scene;
}

Scene side_by_side(const std::vector<Scene>& panels) {
  if (panels.empty()) throw std::invalid_argument("side_by_side: no panels");
  Scene out;
  out.width = 0;
  out.height = 0;
  for (const Scene& p : panels) out.width += p.width, out.height = std::max(out.height, p.height);
  out.view = {0, 0, double(out.width), double(out.height)};
  out.background = panels.front().background;
  double offset = 0;
  for (const Scene& p : panels) {
    // Panel world -> panel pixels (y down) -> figure world (y up): uniform scale plus a shift,
    // since the two y flips cancel; so angles, and arcs, are unchanged.
    const double s = pixels_per_unit(p);
    const Vec2 origin = to_pixel(p, Vec2::Zero());
    const Placement m{s, offset + origin.x(), out.height - origin.y()};
    const double w = p.width, top = out.height, bottom = out.height - p.height;
    Style bg;
    bg.fill = p.background;
    bg.filled = true;
    bg.stroke_width = 0;
    out.items.push_back(Polygon{{{offset, bottom}, {offset + w, bottom}, {offset + w, top}, {offset, top}}, bg});
    for (Item item : p.items) {
      std::visit([&](auto& x) { place(x, m); }, item);
      out.items.push_back(std::move(item));
    }
    offset += w;
  }
  return out;
}

}  // namespace erlangen::render
