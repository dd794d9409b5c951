#include "erlangen/render/convergence_plot.hpp"

#include "erlangen/render/line_plot.hpp"

namespace erlangen::render {

Scene convergence_plot(const std::vector<FlowResult>& runs, const std::string& title) {
  std::vector<Series> by_iteration, by_time;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Series iteration_series, time_series;
    iteration_series.label = time_series.label = flow_method_name(runs[i].method);
    iteration_series.color = time_series.color = categorical_color(int(i));
    iteration_series.markers = time_series.markers = runs[i].history.size() < 60;
    for (const FlowIterate& it : runs[i].history) {
      iteration_series.x.push_back(it.iteration);
      iteration_series.y.push_back(it.max_curvature_error);
      time_series.x.push_back(it.seconds);
      time_series.y.push_back(it.max_curvature_error);
    }
    by_iteration.push_back(std::move(iteration_series));
    by_time.push_back(std::move(time_series));
  }
  PlotOptions left;
  left.title = title;
  left.x_label = "iteration";
  left.y_label = "max |K_i| (radians)";
  left.log_y = true;
  left.width = 700, left.height = 500;
  PlotOptions right = left;
  right.title = "the same against time";
  right.x_label = "seconds";
  return side_by_side({line_plot(by_iteration, left), line_plot(by_time, right)});
}

}  // namespace erlangen::render
