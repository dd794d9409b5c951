// The paper's Fig. 9: the curvature error of Ricci flow runs on a log scale, against iteration
// (left) and against time (right), one curve per run (Newton and gradient descent).
#pragma once

#include "erlangen/flow/ricci_flow.hpp"
#include "erlangen/render/canvas.hpp"

#include <string>
#include <vector>

namespace erlangen::render {

Scene convergence_plot(const std::vector<FlowResult>& runs, const std::string& title);

}  // namespace erlangen::render
