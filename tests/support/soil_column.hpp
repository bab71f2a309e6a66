#pragma once
// The all-SPH reference of the tied-wave tests (examples/tied-wave*.toml): the same elastic soil
// column and striker, SPH from x = 0 to 1 m (its far-end echo comes back after the runs), so
// the SPH pulse's own rounding and decay can be told apart from what the tie does.
namespace bastion::test {

inline const char* kAllSphSoilColumn = R"(
[run]
dimension = 2
end_time = 9.0e-4
cfl = 0.3
[sph]
viscosity_linear = 0.2
viscosity_quadratic = 0.4
[materials.soil]
density = 1800.0
eos = { type = "linear", bulk_modulus = 1.0e9 }
strength = { type = "elastic", shear_modulus = 6.0e8 }
[[bodies]]
name = "striker"
material = "soil"
spacing = 0.005
velocity = [1.0, 0.0]
shape = { type = "box", min = [0.0, 0.0], max = [0.05, 0.02] }
[[bodies]]
name = "soil_sph"
material = "soil"
spacing = 0.005
shape = { type = "box", min = [0.05, 0.0], max = [1.0, 0.02] }
[[boundaries]]
type = "symmetry"
axis = "y"
position = 0.0
[[boundaries]]
type = "symmetry"
axis = "y"
position = 0.02
)";

}  // namespace bastion::test
