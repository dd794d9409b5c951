#include "erlangen/render/line_plot.hpp"

#include "../test_support.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen::render {
namespace {

std::vector<std::string> texts(const Scene& scene) {
  std::vector<std::string> out;
  for (const Item& item : scene.items)
    if (const auto* t = std::get_if<Text>(&item)) out.push_back(t->text);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The polylines drawn in `color` (series lines; grid and axes are grey and black).
std::vector<Polyline> lines_in(const Scene& scene, const Rgb& color) {
  std::vector<Polyline> out;
  for (const Item& item : scene.items)
    if (const auto* p = std::get_if<Polyline>(&item); p && p->style.stroke == color && p->points.size() > 2)
      out.push_back(*p);
  return out;
}

struct Box {
  double x0, y0, x1, y1;  // world
  bool contains(const Vec2& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
};

Box bounds(const Polygon& p) {
  Box b{1e300, 1e300, -1e300, -1e300};
  for (const Vec2& v : p.points)
    b = {std::min(b.x0, v.x()), std::min(b.y0, v.y()), std::max(b.x1, v.x()), std::max(b.y1, v.y())};
  return b;
}

// Polygons in drawing order: the plot frame, then the legend box.
std::vector<Polygon> polygons(const Scene& scene) {
  std::vector<Polygon> out;
  for (const Item& item : scene.items)
    if (const auto* p = std::get_if<Polygon>(&item)) out.push_back(*p);
  return out;
}

bool is_125_step(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  for (double m : {1.0, 2.0, 5.0})
    if (std::abs(mantissa - m) < 1e-9) return true;
  return false;
}

TEST(LinePlotTicks, LinearTicksFor0To7Point3) {
  const std::vector<double> t = linear_ticks(0, 7.3);
  const std::vector<double> ones = {0, 1, 2, 3, 4, 5, 6, 7}, twos = {0, 2, 4, 6};
  EXPECT_TRUE(t == ones || t == twos) << ::testing::PrintToString(t);
}

TEST(LinePlotTicks, LinearTicksAreEvenOneTwoFiveStepsInsideTheRange) {
  for (auto [lo, hi] : {std::pair{0.0013, 0.0871}, {-3.2, 4.1}, {100.0, 100.5}, {-1e7, 3e7}, {0.0, 1.0}}) {
    const std::vector<double> t = linear_ticks(lo, hi);
    ASSERT_GE(t.size(), 3u) << lo << ".." << hi;
    EXPECT_LE(t.size(), 12u);
    EXPECT_GE(t.front(), lo);
    EXPECT_LE(t.back(), hi);
    const double step = t[1] - t[0];
    EXPECT_TRUE(is_125_step(step)) << step;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9 * step);
  }
  EXPECT_EQ(linear_ticks(-3.2, 4.1)[0], -3.0);
  // Degenerate input gives few or no ticks, never a hang.
  EXPECT_EQ(linear_ticks(2.5, 2.5), std::vector<double>{2.5});
  EXPECT_TRUE(linear_ticks(1.0, 0.0).empty());
  EXPECT_TRUE(linear_ticks(0.0, INFINITY).empty());
  EXPECT_TRUE(linear_ticks(1e20, 1e20 + 1e5).empty());  // doubles 16384 apart: uneven ticks
  EXPECT_TRUE(linear_ticks(1e300, std::nextafter(1e300, INFINITY)).empty());
  EXPECT_LE(linear_ticks(-1.7e308, 1.7e308).size(), 12u);
}

TEST(LinePlot, ExtremeDataDoesNotBreakTheScene) {
  PlotOptions lin, log;
  log.log_x = log.log_y = true;
  for (const PlotOptions& o : {lin, log}) {
    const Series s{"s", {5e-324, 1e-300, 1e300, 1.7e308}, {1.7e308, 1e20, 1e20 * (1 + 1e-15), 5e-324}};
    const Scene scene = line_plot({s, Series{"const", {}, {3, 3, 3}}}, o);
    EXPECT_NO_THROW(to_svg(scene));
  }
}

TEST(LinePlotTicks, LogTicksFor1eMinus12To1) {
  const std::vector<double> t = log_ticks(1e-12, 1.0);
  ASSERT_FALSE(t.empty());
  EXPECT_LE(t.size(), 8u);
  std::vector<std::string> labels;
  for (double p : t) labels.push_back(log_tick_label(p));
  EXPECT_TRUE(has(labels, "1e-12")) << ::testing::PrintToString(labels);
  EXPECT_TRUE(has(labels, "1")) << ::testing::PrintToString(labels);
  EXPECT_EQ(t.front(), 1e-12);
  EXPECT_EQ(t.back(), 1.0);
}

TEST(LinePlotTicks, Labels) {
  EXPECT_EQ(log_tick_label(1e-10), "1e-10");
  EXPECT_EQ(log_tick_label(1e3), "1e3");
  EXPECT_EQ(log_tick_label(100), "100");
  EXPECT_EQ(log_tick_label(0.01), "0.01");
  EXPECT_EQ(log_tick_label(1), "1");
  EXPECT_EQ(linear_tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(linear_tick_label(3, 1), "3");
  EXPECT_EQ(linear_tick_label(-1500, 500), "-1500");
  EXPECT_EQ(linear_tick_label(1e-17, 0.2), "0.0");  // accumulated rounding is not "-0.0" or "1e-17"
  EXPECT_EQ(linear_tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(linear_tick_label(1.5e7, 5e6), "1.5e7");
  EXPECT_EQ(linear_tick_label(3e7, 5e6), "3e7");
  EXPECT_EQ(linear_tick_label(1000002, 2), "1000002");  // not "1e6" like its neighbours
  EXPECT_EQ(linear_tick_label(2e-6, 1e-6), "2e-6");
}

TEST(LinePlot, LogAxisSpanning1eMinus12To1IsLabelledAtBothEnds) {
  Series s{"error", {}, {}};
  for (int k = 0; k <= 12; ++k) s.y.push_back(std::pow(10.0, -k));
  PlotOptions o;
  o.log_y = true;
  const std::vector<std::string> t = texts(line_plot({s}, o));
  EXPECT_TRUE(has(t, "1e-12")) << ::testing::PrintToString(t);
  EXPECT_TRUE(has(t, "1")) << ::testing::PrintToString(t);
  EXPECT_TRUE(has(t, "error"));
}

TEST(LinePlot, NonPositiveValuesOnLogAxesAreSkipped) {
  Series s{"s", {1, 2, 3, 4, 5, 6}, {1, 0, -1, 1e-3, 1e-4, 1e-5}};
  s.markers = true;
  PlotOptions o;
  o.log_y = true;
  o.log_x = true;
  Scene scene;
  ASSERT_NO_THROW(scene = line_plot({s}, o));
  long markers = 0;
  for (const Item& item : scene.items)
    if (const auto* c = std::get_if<Circle>(&item); c && c->style.fill == s.color) ++markers;
  EXPECT_EQ(markers, 4 + 1);  // four usable points, plus the legend sample
  const std::string svg = to_svg(scene);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_EQ(test::xml_problem(svg), "");
  // The line breaks at the skipped points instead of joining 1 to 1e-3.
  for (const Item& item : scene.items)
    if (const auto* p = std::get_if<Polyline>(&item); p && p->style.stroke == s.color) EXPECT_NE(p->points.size(), 4u);

  Series nothing{"none", {}, {0, -1}};
  EXPECT_NO_THROW(line_plot({nothing}, o));
  EXPECT_NO_THROW(line_plot({}, o));
}

TEST(LinePlot, RejectsMismatchedSeriesAndTinySizes) {
  EXPECT_THROW(line_plot({Series{"bad", {1, 2, 3}, {1, 2}}}, {}), std::invalid_argument);
  PlotOptions tiny;
  tiny.width = 50;
  EXPECT_THROW(line_plot({}, tiny), std::invalid_argument);
}

TEST(LinePlot, DataLiesInsideTheFrameInOrder) {
  Series s{"s", {0, 1, 2, 3, 7.3}, {5, -2, 3, 0, 1}};
  PlotOptions o;
  const Scene scene = line_plot({s}, o);
  EXPECT_EQ(scene.width, 900);
  EXPECT_EQ(scene.height, 600);
  const auto lines = lines_in(scene, s.color);
  ASSERT_EQ(lines.size(), 1u);
  const Box frame = bounds(polygons(scene).at(0));
  const auto& pts = lines[0].points;
  ASSERT_EQ(pts.size(), 5u);
  for (const Vec2& p : pts) EXPECT_TRUE(frame.contains(p)) << p.transpose();
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_GT(pts[i].x(), pts[i - 1].x());
  // y = 5 is highest, y = -2 lowest: world y is up.
  EXPECT_GT(pts[0].y(), pts[2].y());
  EXPECT_LT(pts[1].y(), pts[3].y());
  const std::vector<std::string> t = texts(scene);
  for (const char* label : {"0", "1", "2", "3", "4", "5", "6", "7"}) EXPECT_TRUE(has(t, label)) << label;
}

TEST(LinePlot, BestLegendAvoidsTheData) {
  // A curve filling the top-right and bottom-left: the legend must go to another corner.
  for (bool rising : {true, false}) {
    Series s{"curve", {}, {}};
    for (int i = 0; i <= 100; ++i) {
      s.x.push_back(i);
      s.y.push_back(rising ? i : 100 - i);
    }
    Series other{"second curve with a long label", s.x, s.y, categorical_color(1)};
    for (double& y : other.y) y = rising ? y + 3 : y - 3;
    PlotOptions o;
    o.title = "legend";
    const Scene scene = line_plot({s, other}, o);
    const std::vector<Polygon> boxes = polygons(scene);
    ASSERT_EQ(boxes.size(), 2u);
    const Box legend = bounds(boxes[1]), frame = bounds(boxes[0]);
    EXPECT_TRUE(frame.contains({legend.x0, legend.y0}) && frame.contains({legend.x1, legend.y1}));
    for (const Series* series : {&s, &other})
      for (const Polyline& p : lines_in(scene, series->color))
        for (const Vec2& v : p.points) EXPECT_FALSE(legend.contains(v)) << v.transpose();
    const std::vector<std::string> t = texts(scene);
    EXPECT_TRUE(has(t, "curve"));
    EXPECT_TRUE(has(t, "second curve with a long label"));
  }
}

TEST(LinePlot, TickLabelsDoNotOverlap) {
  for (bool log : {false, true}) {
    Series s{"s", {}, {}};
    for (int i = 0; i <= 40; ++i) {
      s.x.push_back(log ? std::pow(10.0, -20 + i * 0.5) : 1234567.0 * i);
      s.y.push_back(log ? std::pow(10.0, -i * 0.4) : 0.001 * i);
    }
    PlotOptions o;
    o.log_x = o.log_y = log;
    o.width = 500;
    o.height = 300;
    const Scene scene = line_plot({s}, o);
    std::vector<const Text*> bottom, side;  // x and y tick labels
    for (const Item& item : scene.items)
      if (const auto* t = std::get_if<Text>(&item)) {
        if (t->baseline == TextBaseline::Top && t->anchor == TextAnchor::Middle && t->rotation == 0 && !t->bold)
          bottom.push_back(t);
        if (t->anchor == TextAnchor::End) side.push_back(t);
      }
    ASSERT_GE(bottom.size(), 3u);
    ASSERT_GE(side.size(), 3u);
    for (std::size_t i = 1; i < bottom.size(); ++i) {
      const double gap = bottom[i]->position.x() - bottom[i - 1]->position.x();
      const double half_widths =
          0.5 * (text_width(bottom[i]->text, bottom[i]->size) + text_width(bottom[i - 1]->text, bottom[i - 1]->size));
      EXPECT_GT(gap, half_widths + 4) << bottom[i - 1]->text << " | " << bottom[i]->text;
    }
    for (std::size_t i = 1; i < side.size(); ++i)
      EXPECT_GT(std::abs(side[i]->position.y() - side[i - 1]->position.y()), 1.5 * side[i]->size);
    for (const Text* t : bottom) {  // labels stay inside the image
      const double w = text_width(t->text, t->size);
      EXPECT_GE(t->position.x() - 0.5 * w, 0.0) << t->text;
      EXPECT_LE(t->position.x() + 0.5 * w, o.width) << t->text;
    }
  }
}

TEST(LinePlot, SideBySideKeepsPanelsInPlace) {
  Scene a, b;
  a.view = {0, 0, 3, 2};
  a.width = 300;
  a.height = 200;
  a.items.push_back(Circle{{3, 2}, 0.5, Style{}});
  b.view = {-1, -1, 1, 1};
  b.width = b.height = 250;
  b.background = {10, 20, 30};
  b.items.push_back(Arc{{1, -1}, 1.0, 0.5, 2.0, Style{}});
  b.items.push_back(Text{{-1, 1}, "corner", 11});
  const Scene both = side_by_side({a, b});
  EXPECT_EQ(both.width, 550);
  EXPECT_EQ(both.height, 250);
  ASSERT_EQ(both.items.size(), 2u + 3u);  // a background per panel plus the items
  const auto& circle = std::get<Circle>(both.items[1]);
  const auto& arc = std::get<Arc>(both.items[3]);
  const auto& text = std::get<Text>(both.items[4]);
  // Each item lands on the pixel it had in its panel, shifted right by the panels before it.
  EXPECT_TRUE(to_pixel(both, circle.center).isApprox(to_pixel(a, {3, 2})));
  EXPECT_DOUBLE_EQ(circle.radius * pixels_per_unit(both), 0.5 * pixels_per_unit(a));
  EXPECT_TRUE(to_pixel(both, arc.center).isApprox(to_pixel(b, {1, -1}) + Vec2(300, 0)));
  EXPECT_DOUBLE_EQ(arc.radius * pixels_per_unit(both), pixels_per_unit(b));
  EXPECT_EQ(arc.start_angle, 0.5);
  EXPECT_EQ(arc.end_angle, 2.0);
  EXPECT_TRUE(to_pixel(both, text.position).isApprox(Vec2(300, 0)));
  EXPECT_EQ(std::get<Polygon>(both.items[2]).style.fill, b.background);
  EXPECT_THROW(side_by_side({}), std::invalid_argument);
}

// The paper's Fig. 9 kind of figure: log curvature error against iteration and against time,
// Newton and gradient descent in each panel. Written to /tmp for a person to look at.
TEST(LinePlot, ConvergenceFigureExample) {
  Series newton{"Newton", {}, {}, categorical_color(0), true};
  Series descent{"gradient descent", {}, {}, categorical_color(1), false};
  std::vector<double> newton_time, descent_time;
  // Quadratic convergence, ending at an exact zero that the log axis must skip.
  newton.y = {0.8, 0.35, 0.06, 2.1e-3, 3.5e-6, 1.1e-11, 0.0};
  for (std::size_t i = 0; i < newton.y.size(); ++i) {
    newton.x.push_back(double(i));
    newton_time.push_back(0.35 * double(i));
  }
  for (int i = 0; i <= 400; ++i) {
    descent.x.push_back(i);
    descent.y.push_back(0.8 * std::pow(0.93, i));
    descent_time.push_back(0.004 * i);
  }
  PlotOptions by_iteration;
  by_iteration.title = "Curvature error by iteration";
  by_iteration.x_label = "iteration";
  by_iteration.y_label = "max |K - K target|";
  by_iteration.log_y = true;
  by_iteration.width = 800;
  by_iteration.height = 540;
  PlotOptions by_time = by_iteration;
  by_time.title = "Curvature error by time";
  by_time.x_label = "time [s]";
  Series newton_t = newton, descent_t = descent;
  newton_t.x = newton_time;
  descent_t.x = descent_time;
  const Scene figure =
      side_by_side({line_plot({newton, descent}, by_iteration), line_plot({newton_t, descent_t}, by_time)});
  const std::string png = "/tmp/erlangen_line_plot_example.png", svg = "/tmp/erlangen_line_plot_example.svg";
  write_png(figure, png);
  write_svg(figure, svg);
  const test::PngHeader h = test::png_header(png);
  EXPECT_TRUE(h.signature_ok);
  EXPECT_EQ(h.width, 1600u);
  EXPECT_EQ(h.height, 540u);
  EXPECT_EQ(test::xml_problem(test::read_text(svg)), "");
}

}  // namespace
}  // namespace erlangen::render
