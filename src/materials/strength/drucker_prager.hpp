#pragma once
// Drucker-Prager pressure-dependent yield with non-associated flow, for soils.
//
// Yield: q = sqrt(3 J2) <= Y(p), p the pressure (compression positive), in one of two forms:
//  - linear, matched to Mohr-Coulomb in triaxial compression (outer cone; e.g. de Souza Neto,
//    Peric & Owen 2008, Computational Methods for Plasticity, Sec. 6.4.2):
//        Y(p) = min(q0 + M p, Y_max),  M = 6 sin(phi) / (3 - sin(phi)),
//                                      q0 = 6 c cos(phi) / (3 - sin(phi))
//    phi friction angle, c cohesion; Y = 0 below the apex p = -q0/M.
//  - piecewise linear through up to 10 (p, Y) points (AUTODYN's "Drucker-Prager piecewise"
//    yield vs pressure), constant beyond the last point, the first segment extended below the
//    first point down to Y = 0.
// Flow: plastic potential g = q - M_psi p, M_psi = 6 sin(psi) / (3 - sin(psi)), psi the
// dilation angle. The return for a trial (q*, p*) solves
//        q* - 3 G dl = Y(p* + K M_psi dl)
// (bisection / regula falsi on dl; closed form when psi = 0), then q = q* - 3 G dl and the
// plastic volume increases by M_psi dl. With psi = 0 there is no plastic volume change and the
// return changes the deviator only (p is the EOS pressure, untouched). With psi > 0 the
// dilation is kept in st.extra1 (accumulated plastic volumetric strain, -) and the point's
// pressure is p_EOS + K * extra1: under confinement, dilatancy raises the pressure. K is the
// `bulk_modulus` input (Pa), required with dilation.
// Tension cut-off: beyond the apex (Y = 0) the deviator is zero; with `tension_limit` T the
// pressure is also held at p >= -T (a hydro tensile limit without failure; use the
// tension_cutoff failure model for a limit after which the point carries no tension at all).
// Shear modulus: constant; piecewise linear in density (e.g. Laine & Sandvik's sand); or from a
// Poisson ratio and the EOS's current bulk modulus K = rho c_bulk^2:
//   G = 3 K (1 - 2 nu) / (2 (1 + nu))     (the EOS is bound by Material's constructor)
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/params.hpp"
#include "materials/material.hpp"
#include "materials/strength/elastic_trial.hpp"
#include "materials/table1d.hpp"

namespace bastion {

struct DruckerPragerParams {
  // shear modulus: constant g, or g_table (density kg/m3 -> Pa) when it has points
  double shear_modulus = 0.0;
  Table1D shear_table;
  double poisson_ratio = -2.0;  // in (-1, 0.5) when G follows the EOS bulk modulus; else unused
  // yield: linear (q0, M, y_max) unless yield_table has points
  double q0 = 0.0, M = 0.0, y_max = std::numeric_limits<double>::infinity();
  Table1D yield_table;  // pressure Pa -> Y Pa
  double m_psi = 0.0;         // dilation slope 6 sin(psi) / (3 - sin(psi))
  double bulk_modulus = 0.0;  // Pa, for the dilation pressure
  double tension_limit = std::numeric_limits<double>::infinity();  // Pa (magnitude)
};

class DruckerPragerStrength final : public Strength {
 public:
  explicit DruckerPragerStrength(DruckerPragerParams p) : d_(std::move(p)) {}
  std::string name() const override { return "drucker_prager"; }

  /// Yield stress (Pa) at pressure p (Pa, compression positive).
  double yield(double p) const {
    double y;
    if (d_.yield_table.size() > 0) {
      y = d_.yield_table(p, Table1D::Beyond::kExtrapolate, Table1D::Beyond::kClamp);
    } else {
      y = std::min(d_.q0 + d_.M * p, d_.y_max);
    }
    return y > 0.0 ? y : 0.0;
  }
  double shear_modulus(const PointState& st) const override {
    if (d_.poisson_ratio > -1.0) {
      if (!eos_) throw std::logic_error("drucker_prager: poisson_ratio needs the EOS (use it inside a Material)");
      PointState probe = st;  // the EOS may touch history; work on a copy
      const double c2 = eos_->evaluate(probe);
      const double nu = d_.poisson_ratio;
      return 3.0 * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu)) * st.rho * (c2 > 0.0 ? c2 : 0.0);
    }
    if (d_.shear_table.size() == 0) return d_.shear_modulus;
    // Below the table (soil loosened past its reference density: ejecta, a broken-up mound)
    // G falls with the density, so a lone, nearly massless particle keeps the table's shear
    // wave speed sqrt(G0 / rho0) instead of sqrt(G0 / rho), which set the time step of a
    // whole crater run (a soil particle at 0.0014 kg/m3 had c = 2.7e5 m/s).
    const double rho0 = d_.shear_table.x.front();
    return st.rho < rho0 ? d_.shear_table.y.front() * st.rho / rho0 : d_.shear_table(st.rho);
  }
  void bind(const Eos& eos) override { eos_ = &eos; }

  void update(PointState& st, const StepInput& in) const override {
    const double g = shear_modulus(st);
    if (d_.m_psi > 0.0) st.p += d_.bulk_modulus * st.extra1;
    if (st.p < -d_.tension_limit) st.p = -d_.tension_limit;
    st.s = jaumann_elastic_trial(st.s, in, g);
    st.strain_rate = effective_strain_rate(in);
    const double q = von_mises(st.s);
    const double y0 = yield(st.p);
    if (q <= y0) {
      st.eps_p_rate = 0.0;
      return;
    }
    double dl;
    if (d_.m_psi == 0.0) {
      dl = (q - y0) / (3.0 * g);
    } else {
      // f(dl) = q - 3 G dl - Y(p + K M_psi dl): decreasing; f(0) > 0, f(q/3G) <= 0.
      const double kb = d_.bulk_modulus * d_.m_psi;
      auto f = [&](double x) { return q - 3.0 * g * x - yield(st.p + kb * x); };
      double a = 0.0, b = q / (3.0 * g), fa = f(a), fb = f(b);
      dl = b;
      int side = 0;
      for (int it = 0; it < 100 && fb != 0.0; ++it) {
        const double c = (fa * b - fb * a) / (fa - fb);  // regula falsi (Illinois)
        const double fc = f(c);
        dl = c;
        if (std::abs(fc) <= 1e-12 * q || std::abs(b - a) <= 1e-15 * (q / g)) break;
        if (fc > 0.0) {
          a = c; fa = fc;
          if (side == -1) fb *= 0.5;
          side = -1;
        } else {
          b = c; fb = fc;
          if (side == 1) fa *= 0.5;
          side = 1;
        }
      }
      st.p += kb * dl;
      st.extra1 += d_.m_psi * dl;
    }
    const double qn = std::max(q - 3.0 * g * dl, 0.0);
    st.s *= qn / q;
    st.eps_p += dl;
    st.eps_p_rate = in.dt > 0.0 ? dl / in.dt : 0.0;
  }
  std::vector<std::string> state_fields() const override { return {"plastic_strain", "strain_rate"}; }
  const DruckerPragerParams& params() const { return d_; }

 private:
  DruckerPragerParams d_;
  const Eos* eos_ = nullptr;
};

/// Builder: strength = { type = "drucker_prager", shear_modulus | (shear_modulus_densities,
///   shear_moduli) | poisson_ratio, friction_angle + cohesion [+ max_yield] | (pressures, yield_stresses),
///   dilation_angle, bulk_modulus, tension_limit }.
std::unique_ptr<Strength> make_drucker_prager_strength(const Params& t, double rho0);

}  // namespace bastion
