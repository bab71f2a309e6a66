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

/// A run to 1 s in `dim` dimensions with one material, "steel" (7850 kg/m3, linear EOS K = 160
/// GPa, von Mises G = 80 GPa with the given yield stress, Pa): the head of a test scenario,
/// bodies to follow.
inline std::string steel(int dim, double yield_stress) {
  return fmt::format(
      "[run]\ndimension = {}\nend_time = 1.0\n[materials.steel]\ndensity = 7850.0\n"
      "eos = {{ type = \"linear\", bulk_modulus = 1.6e11 }}\n"
      "strength = {{ type = \"von_mises\", shear_modulus = 8.0e10, yield_stress = {:.17e} }}\n",
      dim, yield_stress);
}
inline std::string steel_2d(double yield_stress) { return steel(2, yield_stress); }

/// Two 0.1 m squares of compressed ideal gas (10 kg/m3, 2e5 J/kg, 1 cm particles), bodies
/// "left" at the origin and "right" 10 m away along x, expanding into vacuum to end_time (s);
/// `sph` is put under [sph], `left_keys` into the left body's table.
inline std::string two_gas_squares(double end_time, const std::string& sph, const std::string& left_keys) {
  std::string s = fmt::format("[run]\ndimension = 2\nend_time = {:.17e}\n[sph]\n{}\n", end_time, sph);
  s += "[materials.gas]\ndensity = 10.0\neos = { type = \"ideal_gas\", gamma = 1.4 }\n";
  for (const auto& [name, x0] : {std::pair{"left", 0.0}, {"right", 10.0}})
    s += fmt::format("[[bodies]]\nname = \"{}\"\nmaterial = \"gas\"\nspacing = 0.01\ninternal_energy = 2.0e5\n{}\n"
                     "shape = {{ type = \"box\", min = [{}, 0.0], max = [{}, 0.1] }}\n",
                     name, x0 == 0.0 ? left_keys : "", x0, x0 + 0.1);
  return s;
}

}  // namespace bastion::test
