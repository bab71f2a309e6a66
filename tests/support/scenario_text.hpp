#pragma once
// Scenario text the tests share.
#include <fmt/format.h>

#include <string>
#include <utility>

namespace bastion::test {

/// Four [[boundaries]] symmetry planes closing the 2D box [0, x_max] x [0, y_max] (m): a block at
/// rest in them sees mirror images on every side, as an infinite medium.
inline std::string mirror_box_2d(double x_max, double y_max) {
  std::string s;
  for (const auto& [axis, pos] : {std::pair{"x", 0.0}, {"x", x_max}, {"y", 0.0}, {"y", y_max}})
    s += fmt::format("[[boundaries]]\ntype = \"symmetry\"\naxis = \"{}\"\nposition = {:.17e}\n", axis, pos);
  return s;
}

}  // namespace bastion::test
