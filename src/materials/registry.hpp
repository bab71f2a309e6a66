#pragma once
// Builds materials from parameter tables. A material table has
//   density = ...            reference density, kg/m3
//   eos      = { type = "...", ... }
//   strength = { type = "...", ... }   (optional; none = hydrodynamic)
//   failure  = { type = "...", ... }   (optional; or an array of such tables, applied in order)
//   erosion  = { ... }                 (optional; applied after the failure models)
//   preset   = "NAME"                  (optional; library values, any key overridable)
// Each model type has one builder; add a model by adding a row to the tables in registry.cpp.
// Overriding a preset merges tables deeply (`strength.A = 800e6` keeps the preset's other
// strength keys), except that an array of failure tables replaces the preset's failure list:
// so presets use a single `failure` table plus `erosion`, which stay overridable key by key.
//
// Model keys (SI units; [default]; equations and sources in each model's header):
// eos:
//   ideal_gas      gamma (-)
//   linear         bulk_modulus (Pa)
//   mie_gruneisen  c0 (m/s), s (-), gamma0 (-), a (-) [0]: Us = c0 + s up, Gamma = Gamma0 + a mu
//   jwl            A, B (Pa), R1, R2, omega (-), e0 (J/m3, per initial volume),
//                  detonation_velocity (m/s), cj_pressure (Pa) [0 = not given]; p scaled by burn
//   compaction     densities (kg/m3, first = density), pressures (Pa): loading curve;
//                  sound_speeds (m/s) at sound_speed_densities (kg/m3) [densities]: unloading;
//                  tension_limit (Pa, magnitude) [none]. Max density reached kept in extra0.
//   polynomial     a1, a2, a3 (Pa), b0, b1 (-), t1 (Pa) [a1], t2 (Pa) [0]; mu = rho/density - 1
//   p_alpha        solid_density (kg/m3, >= density: alpha0 = solid_density / density),
//                  crush_pressure, solid_pressure (Pa), compaction_exponent (-),
//                  porous_sound_speed (m/s) [none], and the polynomial keys of the solid
// strength:
//   elastic        shear_modulus (Pa)
//   von_mises      shear_modulus, yield_stress (Pa)
//   johnson_cook   shear_modulus, A, B (Pa), n, C (-), reference_strain_rate (1/s) [1],
//                  melt_temperature (K) [none: no softening] with m (-), room_temperature (K)
//                  [293], specific_heat (J/kg/K) [0: temperature not tracked],
//                  taylor_quinney (-) [0.9]
//   drucker_prager shear_modulus (Pa) | shear_modulus_densities (kg/m3) + shear_moduli (Pa)
//                  | poisson_ratio (-, G from the EOS bulk modulus rho c^2);
//                  friction_angle (deg) + cohesion (Pa) [0] + max_yield (Pa) [none]
//                  | pressures + yield_stresses (Pa, 2..10 points);
//                  dilation_angle (deg) [0], bulk_modulus (Pa, needed with dilation),
//                  tension_limit (Pa, magnitude) [none]
//   rht            shear_modulus, fc (Pa); ft_fc, fs_fc, a, n, q0 (0.5, 1], b, elastic_fc_ratio,
//                  elastic_ft_ratio, g_ratio (> 1), residual_b, residual_m, d1, d2 (> 0),
//                  min_failure_strain, residual_shear_fraction, rate_exponent_compression,
//                  rate_exponent_tension (-); residual_max (-) [1e20], cap (bool) [true],
//                  reference_rate_compression [3e-5], reference_rate_tension [3e-6] (1/s),
//                  tensile_failure ("hydro" | "none") [hydro]. Hardening fraction in extra0.
// failure:
//   johnson_cook   D1..D5 (-), reference_strain_rate (1/s) [1], room_temperature (K) [293],
//                  melt_temperature (K) (needed when D5 != 0)
//   tension_cutoff tension_limit (Pa, magnitude): below -limit the point fails in tension and
//                  carries no tension afterwards
// erosion (no type): plastic_strain (-), effective_strain (-, accumulated), damage (-): any
//                  limit reached => eroded. At least one.
// Example (TOML):
//   [materials.casing]
//   preset = "STEEL-4340"
//   strength.A = 800e6                       # override one preset key
//   erosion = { plastic_strain = 1.5 }
//   [materials.target]
//   preset = "CONC-35MPA"                    # P-alpha + RHT + erosion (strength/rht_presets.cpp)
//   strength = { fc = 40e6, d1 = 0.04 }
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/params.hpp"
#include "materials/material.hpp"

namespace bastion {

using EosBuilder = std::function<std::unique_ptr<Eos>(const Params& table, double rho0)>;
using StrengthBuilder = std::function<std::unique_ptr<Strength>(const Params& table, double rho0)>;
using FailureBuilder = std::function<std::unique_ptr<Failure>(const Params& table, double rho0)>;

const std::map<std::string, EosBuilder>& eos_builders();
const std::map<std::string, StrengthBuilder>& strength_builders();
const std::map<std::string, FailureBuilder>& failure_builders();

/// Build a material named `name` from its table (merging a preset first when `preset` is set).
/// Throws InputError naming the file, line and key for anything unknown or out of range.
/// The material table with its `preset` merged in (scenario keys override the preset's).
Params resolved_material_table(const Params& given);
std::shared_ptr<const Material> build_material(const std::string& name, const Params& table);

}  // namespace bastion
