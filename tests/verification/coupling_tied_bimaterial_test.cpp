// Tied SPH-FE interface between two materials (coupling/tied_interface.hpp): a plane elastic
// pulse from an SPH soil column into an FE rock column (examples/tied-wave-bimaterial.toml,
// Z2/Z1 = 2.78). Exact 1D coefficients (uniaxial strain, Z = rho c, c = sqrt((K + 4G/3)/rho)):
//   stress            R = (Z2 - Z1)/(Z1 + Z2),  T = 2 Z2/(Z1 + Z2)
//   particle velocity R = (Z1 - Z2)/(Z1 + Z2),  T = 2 Z1/(Z1 + Z2).
// Amplitudes are plateau means over the middle half of each 0.1 ms pulse. The SPH pulse decays
// on its way (artificial viscosity: 0.5 -> 0.471 m/s over 0.45 m), so the incident wave is taken
// where the tie meets it: the all-SPH soil column's plateau at the tied row (x = 0.4975 m). The
// reflected wave is the tied run minus that reference (linear elasticity: the difference is the
// reflection alone) 5 rows (25 mm) from the tie; it loses about 0.7 % in those 25 mm, left
// uncorrected. The transmitted wave is the FE plateau one element past the face. Each
// coefficient is measured twice, from velocities and directly from stresses (sigma_xx, Pa, of
// SPH particles and FE elements; the tied row's own one-sided SPH stress is not used).
// Tolerance as issue 5 states it: T within 5 % of exact, |R - R_exact| < 0.05 (R in units of the
// incident). Total momentum must be conserved to round-off.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coupling/tied_interface.hpp"
#include "support/harness.hpp"
#include "support/soil_column.hpp"

using namespace bastion;

// One thread: a small model on 2 shared cores (results do not depend on the thread count,
// tests/verification/threads_test.cpp).
static const int kOneThread = (omp_set_num_threads(1), 0);


namespace {
constexpr double kZ1 = 1800.0 * 1000.0;  // soil, kg/m2/s
constexpr double kZ2 = 2500.0 * 2000.0;  // rock, kg/m2/s
constexpr double kC1 = 1000.0, kC2 = 2000.0;  // m/s
constexpr double kX0 = 0.05;   // where the pulse starts, m
constexpr double kXi = 0.5;    // interface, m
constexpr double kDur = 1e-4;  // pulse duration, s (100 mm at 1000 m/s)

struct Series {
  std::vector<double> t, v;
  void add(double time, double value) { t.push_back(time); v.push_back(value); }
  double at(double time) const {
    for (size_t k = 1; k < t.size(); ++k)
      if (t[k] >= time) return v[k - 1] + (v[k] - v[k - 1]) * (time - t[k - 1]) / (t[k] - t[k - 1]);
    return v.back();
  }
  /// Mean over the middle half of a pulse that arrives at t0.
  double plateau(double t0) const {
    double s = 0.0;
    const int n = 200;
    for (int k = 0; k < n; ++k) s += at(t0 + 0.25 * kDur + 0.5 * kDur * (k + 0.5) / n);
    return s / n;
  }
};
Series minus(const Series& a, const Series& b) {
  Series d;
  for (size_t k = 0; k < a.t.size(); ++k) d.add(a.t[k], a.v[k] - b.at(a.t[k]));
  return d;
}
double t_incident(double x) { return (x - kX0) / kC1; }
double t_reflected(double x) { return (kXi - kX0) / kC1 + (kXi - x) / kC1; }
double t_transmitted(double x) { return (kXi - kX0) / kC1 + (x - kXi) / kC2; }

/// v_x and sigma_xx (Pa, tension positive) averaged over one SPH row at x, followed by id.
struct SphProbe {
  std::vector<uint32_t> ids;
  SphProbe(const SphSystem<2>& s, double x) {
    for (size_t i = 0; i < s.p.n_real; ++i)
      if (std::abs(s.p.x[i][0] - x) < 1e-6) ids.push_back(s.p.id[i]);
  }
  void sample(const SphSystem<2>& s, double& vx, double& sxx) const {
    vx = sxx = 0.0;
    for (size_t i = 0; i < s.p.n_real; ++i)
      for (uint32_t id : ids)
        if (s.p.id[i] == id) {
          vx += s.p.v[i][0];
          sxx += s.p.pt.s[i][Sym3::XX] - s.p.pt.p[i];
        }
    vx /= ids.size();
    sxx /= ids.size();
  }
};

/// The FE nodes at x (v_x) and the elements whose centre is at xc (sigma_xx, Pa).
struct FeProbe {
  std::vector<int> nodes;
  std::vector<std::pair<size_t, size_t>> elems;  // (block, element)
  FeProbe(const FeBody<2>& fe, double x, double xc) {
    for (size_t n = 0; n < fe.nodes.size(); ++n)
      if (std::abs(fe.nodes.x0[n][0] - x) < 1e-9) nodes.push_back(static_cast<int>(n));
    for (size_t b = 0; b < fe.blocks.size(); ++b)
      for (size_t e = 0; e < fe.blocks[b].size(); ++e) {
        double c = 0.0;
        for (int k = 0; k < 4; ++k) c += 0.25 * fe.nodes.x0[fe.blocks[b].conn[4 * e + k]][0];
        if (std::abs(c - xc) < 1e-9) elems.emplace_back(b, e);
      }
  }
  void sample(const FeBody<2>& fe, double& vx, double& sxx) const {
    vx = sxx = 0.0;
    for (int n : nodes) vx += fe.nodes.v[n][0];
    for (auto [b, e] : elems) sxx += fe.blocks[b].pt.s[e][Sym3::XX] - fe.blocks[b].pt.p[e];
    vx /= nodes.size();
    sxx /= elems.size();
  }
};

}  // namespace

TEST(TiedWaveBimaterial, ReflectsAndTransmitsByImpedanceAndConservesMomentum) {
  // SPH rows (m): the tied row, the reflected-wave gauge 5 rows from it (incident and reflected
  // overlap there, so tied minus reference), and 0.4225 where they pass apart in time.
  const double x_tied = 0.4975, x_r = 0.4725, x_far = 0.4225, t_end = 7.0e-4;
  const double xs[] = {x_tied, x_r, x_far};
  const double x_fe = 0.51;  // FE nodes one element past the face; element centre 0.505 m

  Params root = test::load_example("tied-wave-bimaterial.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const TiedInterface<2>* tie = nullptr;
  for (const auto& i : sim.interactions)
    if (auto* t = dynamic_cast<const TiedInterface<2>*>(i.get())) tie = t;
  ASSERT_NE(tie, nullptr);
  EXPECT_EQ(tie->face_bound(), 4u);  // the last row of a 4-particle-wide column
  EXPECT_EQ(tie->element_bound(), 0u);
  std::vector<SphProbe> sp;
  for (double x : xs) sp.emplace_back(*sim.sph, x);
  for (const auto& p : sp) ASSERT_EQ(p.ids.size(), 4u);
  FeProbe fp(*model.fe, x_fe, x_fe - 0.005);
  ASSERT_EQ(fp.nodes.size(), 5u);
  ASSERT_EQ(fp.elems.size(), 4u);
  const Vec<2> p0 = sim.momentum();
  double scale = 0.0;  // kg m/s per m: sum m |v_x| at the start (the striker)
  for (size_t i = 0; i < sim.sph->p.n_real; ++i) scale += sim.sph->p.m[i] * std::abs(sim.sph->p.v[i][0]);
  std::vector<Series> sv(3), ss(3);
  Series fv, fs;
  double worst_dp = 0.0;
  while (sim.time < t_end) {
    sim.step();
    double v, s;
    for (size_t k = 0; k < sp.size(); ++k) { sp[k].sample(*sim.sph, v, s); sv[k].add(sim.time, v); ss[k].add(sim.time, s); }
    fp.sample(*model.fe, v, s);
    fv.add(sim.time, v);
    fs.add(sim.time, s);
    worst_dp = std::max(worst_dp, std::abs(sim.momentum()[0] - p0[0]));
  }

  Params ref_root = parse_toml_params(test::kAllSphSoilColumn, "reference.toml");
  Model<2> ref = build_model<2>(ref_root);
  ref.sim->initialize();
  std::vector<SphProbe> rp;
  for (double x : xs) rp.emplace_back(*ref.sim->sph, x);
  std::vector<Series> rv(3), rs(3);
  while (ref.sim->time < t_end) {
    ref.sim->step();
    double v, s;
    for (size_t k = 0; k < rp.size(); ++k) { rp[k].sample(*ref.sim->sph, v, s); rv[k].add(ref.sim->time, v); rs[k].add(ref.sim->time, s); }
  }

  // Incident at the tie (all-SPH reference at the tied row), reflected at x_r, transmitted in FE.
  const double vI = rv[0].plateau(t_incident(x_tied)), sI = rs[0].plateau(t_incident(x_tied));
  const double vR = minus(sv[1], rv[1]).plateau(t_reflected(x_r)), sR = minus(ss[1], rs[1]).plateau(t_reflected(x_r));
  const double vT = fv.plateau(t_transmitted(x_fe)), sT = fs.plateau(t_transmitted(x_fe - 0.005));
  const double R_s = (kZ2 - kZ1) / (kZ1 + kZ2), T_s = 2 * kZ2 / (kZ1 + kZ2);
  const double R_v = (kZ1 - kZ2) / (kZ1 + kZ2), T_v = 2 * kZ1 / (kZ1 + kZ2);
  std::printf("incident at the tie (all SPH, x = %.4f m): v %.5f m/s, sigma_xx %.4e Pa (sigma/v %.4e, Z1 %.4e)\n",
              x_tied, vI, sI, -sI / vI, kZ1);
  std::printf("pulse decay in SPH: incident at x = %.4f m %.5f m/s, at x = %.4f m %.5f m/s\n", x_far,
              rv[2].plateau(t_incident(x_far)), x_r, rv[1].plateau(t_incident(x_r)));
  std::printf("stress   R %.4f (exact %.4f)  T %.4f (exact %.4f)\n", sR / sI, R_s, sT / sI, T_s);
  std::printf("velocity R %.4f (exact %.4f)  T %.4f (exact %.4f)\n", vR / vI, R_v, vT / vI, T_v);
  std::printf("reflected at x = %.4f m (apart in time from the incident): stress R %.4f, velocity R %.4f\n", x_far,
              minus(ss[2], rs[2]).plateau(t_reflected(x_far)) / sI, minus(sv[2], rv[2]).plateau(t_reflected(x_far)) / vI);
  std::printf("momentum drift %.3e of %.3e kg m/s per m (%.2e)\n", worst_dp, scale, worst_dp / scale);
  EXPECT_NEAR(sT / sI, T_s, 0.05 * T_s);
  EXPECT_NEAR(vT / vI, T_v, 0.05 * T_v);
  EXPECT_NEAR(sR / sI, R_s, 0.05);
  EXPECT_NEAR(vR / vI, R_v, 0.05);
  EXPECT_LT(worst_dp, 1e-12 * scale);
}
