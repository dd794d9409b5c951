// The paper's eight-model tables (§6 and the appendix): Fuchsian generators a1, b1, a2, b2 as
// printed, in the Poincaré form (e^{iθ}, z0) and as Klein matrices. Six printed digits.
#pragma once

#include "erlangen/hyperbolic/klein.hpp"

#include <array>

namespace erlangen::hyperbolic::test {

struct PaperGenerator {
  const char* name;
  PaperMobius poincare;
  std::array<double, 9> klein;  // rows
};

inline const std::array<PaperGenerator, 4>& eight_model() {
  static const std::array<PaperGenerator, 4> g = {{
      {"a1",
       {{-0.631374, 0.775478}, {0.730593, 0.574094}},
       {10.3242, 8.39204, -13.2671, -2.9578, -1.08348, 2.98706, -10.6929, -8.4024, 13.6359}},
      {"b1",
       {{0.035487, -0.999370}, {0.185274, -0.945890}},
       {4.86605, -26.0235, -26.4556, 2.14144, -5.86616, -6.16422, -5.22151, 26.6577, 27.1826}},
      {"a2",
       {{-0.473156, 0.880978}, {-0.798610, -0.411091}},
       {6.59028, 4.02982, 7.65972, -5.0888, -1.69285, -5.26893, 8.26606, 4.25502, 9.35056}},
      {"b2",
       {{-0.044416, -0.999013}, {0.035502, 0.964858}},
       {-0.963558, -28.3933, 28.392, 1.08105, 2.27398, -2.31077, -1.04743, -28.4667, 28.5035}},
  }};
  return g;
}

inline Eigen::Matrix3d klein_table_matrix(const PaperGenerator& g) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = g.klein[3 * i + j];
  return m;
}

}  // namespace erlangen::hyperbolic::test
