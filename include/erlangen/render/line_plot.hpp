// Line charts on the render scene: axes with nice ticks (1-2-5 steps, or powers of ten on log
// axes), grid, legend and title; and panels side by side in one figure (e.g. a convergence plot
// against iteration and against time).
#pragma once

#include "erlangen/render/canvas.hpp"

#include <string>
#include <vector>

namespace erlangen::render {

struct Series {
  std::string label;      // legend text; series with an empty label are left out of the legend
  std::vector<double> x;  // empty: the points are plotted against their index 0, 1, 2, ...
  std::vector<double> y;
  Rgb color = categorical_color(0);
  bool markers = false;     // a dot at every point
  double line_width = 2.0;  // pixels; 0 draws markers only
};

enum class LegendPlacement { Best, TopRight, TopLeft, BottomLeft, BottomRight, None };

struct PlotOptions {
  std::string title, x_label, y_label;
  bool log_y = false;                              // non-positive y values are skipped (the line breaks there)
  bool log_x = false;                              // likewise for x
  int width = 900, height = 600;                   // pixels
  bool grid = true;                                // light lines at the major ticks
  LegendPlacement legend = LegendPlacement::Best;  // Best: the corner covering the fewest points
};

// The plot as a scene whose world coordinates are pixels with y up (view box 0..width x
// 0..height). Points with a non-finite coordinate are skipped like non-positive ones on log
// axes. \throw std::invalid_argument when a series has x and y of different lengths or the size
// is too small to hold the axes (under 200 x 150).
Scene line_plot(const std::vector<Series>& series, const PlotOptions& options);

// The scenes left to right in one figure, top-aligned, each at its own pixel size and with its
// own background; the result's world coordinates are its pixels with y up.
Scene side_by_side(const std::vector<Scene>& panels);

// Tick positions inside [lo, hi]: multiples of a 1, 2 or 5 times 10^k step chosen for about
// `target` ticks. None when the range is empty, not finite, or below 1e-10 of its magnitude
// (the ticks would not be evenly spaced doubles).
std::vector<double> linear_ticks(double lo, double hi, int target = 6);

// Powers of ten inside [lo, hi] (0 < lo <= hi), every decade or every k-th so that at most
// `max_ticks` remain, the exponents being multiples of k.
std::vector<double> log_ticks(double lo, double hi, int max_ticks = 8);

// "0.25", "-3", "1500", "1.5e7" for linear ticks at spacing `step` (with the digits that tell
// neighbours apart); "1e-10", "0.01", "1", "100", "1e3" for powers of ten.
std::string linear_tick_label(double value, double step);
std::string log_tick_label(double power_of_ten);

}  // namespace erlangen::render
