#pragma once
// Structure-of-arrays storage of PointState for many points (SPH particles, FE integration
// points). gather/scatter move one point in and out of the material update.
#include <string>
#include <vector>

#include "materials/material_point.hpp"

namespace bastion {

struct PointArrays {
  std::vector<double> rho, e, p, c, eps_p, eps_p_rate, damage, alpha, temperature, burn, strain_rate,
      eff_strain, extra0, extra1;
  std::vector<Sym3> s;
  std::vector<uint8_t> status;

  size_t size() const { return rho.size(); }
  void resize(size_t n);
  PointState gather(size_t i) const;
  void scatter(size_t i, const PointState& st);
  /// Reorder: new[k] = old[perm[k]].
  void permute(const std::vector<uint32_t>& perm);
  /// Copy point `from` into slot `to` (ghosts mirror their source).
  void copy(size_t to, size_t from);
  /// f(array) for every per-point array (permute, copy, and the ranks' particle records).
  template <class F>
  void for_each_array(F&& f) {
    f(rho); f(e); f(p); f(c); f(eps_p); f(eps_p_rate); f(damage); f(alpha);
    f(temperature); f(burn); f(strain_rate); f(eff_strain); f(extra0); f(extra1); f(s); f(status);
  }
  /// The arrays an SPH partner's forces read: density, pressure, sound speed, deviator, status.
  template <class F>
  void for_each_stress_array(F&& f) {
    f(rho); f(p); f(c); f(s); f(status);
  }
  /// Output field by name ("plastic_strain", "damage", "distension", "temperature",
  /// "burn_fraction", "strain_rate", "plastic_strain_rate", "effective_strain"), or nullptr.
  const std::vector<double>* scalar_field(const std::string& name) const;
};

/// Every optional state field name PointArrays::scalar_field knows.
const std::vector<std::string>& known_state_fields();

}  // namespace bastion
