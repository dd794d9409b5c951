// The JSON of a flow and of a uniformization metric, as metric.json and structure.json's "flow"
// hold them (docs/metric.md).
#pragma once

#include "erlangen/flow/uniformization.hpp"

#include <nlohmann/json.hpp>

namespace erlangen {

// A flow's status, counts and history.
nlohmann::json flow_summary_json(const FlowResult& flow);
// The whole metric: the flow, its scheme, the fit, the straightening or the common refinement,
// the conformal accuracy, the double cover; `tolerance` is the flow's, `source` what the lengths were.
nlohmann::json uniformization_json(const Uniformization& u, double tolerance, MetricSource source);
// flow.common_refinement; `used`: the pipeline ran on it.
nlohmann::json common_refinement_json(const CommonRefinement& r, bool used);

}  // namespace erlangen
