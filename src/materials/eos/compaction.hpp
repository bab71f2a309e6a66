#pragma once
// Tabulated compaction EOS for porous soils (AUTODYN "Compaction" EOS as used for dry sand by
// Laine & Sandvik 2001, Proc. 4th Asia-Pacific Conf. on Shock and Impact Loads on Structures,
// Singapore, 361-368; see also Laine & Larsen 2012, 83rd Shock and Vibration Symposium).
//
//   loading  (rho >= rho_max):  p = P_L(rho), piecewise linear through (densities, pressures),
//                               extended beyond the last point with the last slope; rho_max = rho
//   unloading/reloading (rho < rho_max):
//                               p = P_L(rho_max) + c_u(rho_max)^2 (rho - rho_max)
//   tension:                    p >= -tension_limit
//
// c_u(rho) is the unloading (elastic) bulk sound speed, piecewise linear through
// (sound_speed_densities, sound_speeds), constant outside. Compaction is irreversible: rho_max,
// the largest density reached, is history kept in st.extra0 (kg/m3). The returned c^2 is
// c_u(rho_max)^2: the exact dp/drho on the elastic branch, and on the loading branch the faster
// elastic wave (at least the loading slope), which is what the time step must respect.
// Energy-independent (no thermal pressure), as AUTODYN's compaction EOS.
#include <limits>
#include <memory>

#include "core/params.hpp"
#include "materials/material.hpp"
#include "materials/table1d.hpp"

namespace bastion {

class CompactionEos final : public Eos {
 public:
  CompactionEos(double rho0, Table1D loading, Table1D sound_speed, double tension_limit)
      : rho0_(rho0), load_(std::move(loading)), cu_(std::move(sound_speed)), pmin_(-tension_limit) {}
  std::string name() const override { return "compaction"; }

  double evaluate(PointState& st) const override {
    using B = Table1D::Beyond;
    double rmax = st.extra0 > rho0_ ? st.extra0 : rho0_;
    double p, c2;
    if (st.rho >= rmax) {
      rmax = st.rho;
      st.extra0 = rmax;
      p = load_(st.rho, B::kClamp, B::kExtrapolate);
      const double cu = cu_(rmax);
      const double slope = load_.derivative(st.rho, B::kClamp, B::kExtrapolate);
      c2 = cu * cu > slope ? cu * cu : slope;
    } else {
      const double cu = cu_(rmax);
      c2 = cu * cu;
      p = load_(rmax, B::kClamp, B::kExtrapolate) + c2 * (st.rho - rmax);
    }
    st.p = p < pmin_ ? pmin_ : p;
    return c2;
  }
  double reference_density() const override { return rho0_; }
  void init(PointState& st) const override {
    if (st.extra0 < rho0_) st.extra0 = rho0_;
    if (st.rho > st.extra0) st.extra0 = st.rho;
  }
  double compaction_stiffening() const override {
    double c_max = 0.0;
    for (double c : cu_.y) c_max = c > c_max ? c : c_max;
    const double c0 = cu_(rho0_);
    return c0 > 0.0 ? c_max / c0 : std::numeric_limits<double>::infinity();
  }
  const Table1D& loading() const { return load_; }
  const Table1D& unloading_sound_speed() const { return cu_; }

 private:
  double rho0_;
  Table1D load_, cu_;
  double pmin_;
};

/// Builder: eos = { type = "compaction", densities, pressures, sound_speeds,
///                  sound_speed_densities (default: densities), tension_limit (default: none) }.
std::unique_ptr<Eos> make_compaction_eos(const Params& t, double rho0);

}  // namespace bastion
