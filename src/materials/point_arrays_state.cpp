#include "materials/point_arrays_state.hpp"

namespace bastion {

void visit_point_arrays(StateVisitor& v, const std::string& prefix, PointArrays& a) {
  const std::string q = prefix + ".";
  v.array(q + "rho", a.rho); v.array(q + "e", a.e); v.array(q + "p", a.p); v.array(q + "c", a.c);
  v.array(q + "eps_p", a.eps_p); v.array(q + "eps_p_rate", a.eps_p_rate); v.array(q + "damage", a.damage);
  v.array(q + "alpha", a.alpha); v.array(q + "temperature", a.temperature); v.array(q + "burn", a.burn);
  v.array(q + "strain_rate", a.strain_rate); v.array(q + "eff_strain", a.eff_strain);
  v.array(q + "extra0", a.extra0); v.array(q + "extra1", a.extra1); v.array(q + "s", a.s);
  v.array(q + "status", a.status);
}

}  // namespace bastion
