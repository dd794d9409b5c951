#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/render/convergence_plot.hpp"

#include "erlangen/io/metric_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace erlangen::cli {

Action add_flow_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    SurfaceInput input;
    FlowFlags flow;
    bool compare = false;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  add_surface_input_flags(app, o->input);
  add_flow_flags(app, o->flow);
  app.add_flag("--compare", o->compare, "Run Newton and gradient descent and plot both (convergence.svg, .png)");
  app.add_option("-o,--output", o->output, "Output folder")->required();
  return [o, &global]() {
    const SurfaceWithMetric input = load_surface_with_metric(o->input, o->flow, global);
    std::filesystem::create_directories(o->output);
    const std::filesystem::path out(o->output);

    UniformizationOptions options;
    options.scheme = conformal_scheme_from_name(o->flow.scheme);
    options.flow = flow_options(o->flow, global);
    const Uniformization u = uniformize(input.surface.mesh, input.lengths, options);
    end_progress(global);

    nlohmann::json j = uniformization_json(u, o->flow.tolerance, metric_source(o->flow));
    if (o->compare) {
      // The other method from the same start, for the paper's Fig. 9.
      // Gradient descent converges linearly: it runs to max(tolerance, 1e-8) (the paper's
      // comparison) and for at most max(10 s, 50 x the Newton time).
      UniformizationOptions other = options;
      other.flow.method = options.flow.method == FlowMethod::Newton ? FlowMethod::Gradient : FlowMethod::Newton;
      if (other.flow.method == FlowMethod::Gradient) {
        other.flow.tolerance = std::max(other.flow.tolerance, 1e-8);
        other.flow.max_seconds = std::max(10.0, 50 * u.flow.seconds);
      }
      const Uniformization v = uniformize(input.surface.mesh, input.lengths, other);
      end_progress(global);
      std::vector<FlowResult> runs = {u.flow, v.flow};
      if (runs[0].method != FlowMethod::Newton) std::swap(runs[0], runs[1]);
      j["comparison"] = {{flow_method_name(runs[0].method), flow_summary_json(runs[0])},
                         {flow_method_name(runs[1].method), flow_summary_json(runs[1])}};
      const render::Scene figure = render::convergence_plot(
          runs, "Ricci flow on " + std::filesystem::path(o->input.mesh_path).filename().string());
      render::write_svg(figure, (out / "convergence.svg").string());
      render::write_png(figure, (out / "convergence.png").string());
      j["files"].push_back("convergence.svg");
      j["files"].push_back("convergence.png");
    }
    if (u.flow.converged() && u.lengths_on_input.size() == input.surface.mesh.edge_count()) {
      write_edge_lengths((out / "lengths.txt").string(), input.surface, u.lengths_on_input);
      j["files"].push_back("lengths.txt");
    }
    j["files"].push_back("metric.json");
    write_text_file((out / "metric.json").string(), j.dump(2) + "\n");
    if (!u.flow.converged()) throw SolverError(u.flow.outcome().reason + "; see " + (out / "metric.json").string());
    if (!global.quiet)
      std::printf("%s: %s metric, %d iterations, max |K| %.3g, area %.12g, %.2f s\n", o->output.c_str(),
                  background_name(u.background), u.flow.iterations, u.flow.max_curvature_error, u.flow.total_area,
                  u.flow.seconds);
    return 0;
  };
}

}  // namespace erlangen::cli
