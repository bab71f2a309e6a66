// examples/charge-in-soil.toml at coarse resolution (20 mm soil particles, 10 mm charge
// particles): a 1 kg TNT sphere 0.3 m deep in sand, SPH soil in an FE buffer ([[buffers]],
// model/buffers.hpp) with transmitting outer faces, under gravity, geostatic start.
//  * Without the charge the model must stay at rest (every SPH particle and FE node slower
//    than 1e-3 m/s after 0.02 s, about five transits of the P wave across the model) with the
//    FE element stress sigma_v within 1 % of the integrated weight rho g depth. The largest
//    speed on the way is printed too: the first particle column next to the axis starts with
//    a radial residual (the SPH gradient of r sigma_rr across the axis is low there, about half)
//    that rings up to about 3e-3 m/s in the first 0.1 ms and dies away (docs/validation.md).
//  * With the charge: the energy balance closes (kinetic + internal + hourglass - the work of
//    gravity, the boundaries and the tie's initial-equilibrium forces) within 1 %; the soil
//    above the charge is thrown up (a crater forms at this scaled depth, 0.3 m/kg^(1/3)); and
//    the transmitting faces absorb: the kinetic energy left in the FE buffer at 6 ms is under
//    half of what the same run with free outer faces keeps (measured 0.37).
// The peak particle velocities at the gauges are printed beside TM 5-855-1's
// V0 = f 160 (R / W^(1/3))^(-n) ft/s (R ft, W lb; f = 1 fully coupled, n = 2.5-3 for dry sand;
// docs/reference-data.md), which at this resolution is a cross-check, not a pass mark.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "coupling/tied_interface.hpp"
#include "io/toml_params.hpp"
#include "support/harness.hpp"

using namespace bastion;

// One thread: small models on 2 shared cores (results do not depend on the thread count,
// tests/verification/threads_test.cpp).
static const int kOneThread = (omp_set_num_threads(1), 0);

namespace {

std::string example_text() {
  std::ifstream in(test::source_path("examples/charge-in-soil.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace(std::string& s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  ASSERT_NE(k, std::string::npos) << from;
  s.replace(k, from.size(), to);
}

/// The example at the test's resolution; without its charge if `charge` is false.
std::string coarse(bool charge, bool transmitting, double end_time) {
  std::string s = example_text();
  replace(s, "spacing = 0.01                 # m", "spacing = 0.02                 # m");
  replace(s, "spacing = 0.005                # m", "spacing = 0.01                 # m");
  replace(s, "end_time = 6.0e-3", "end_time = " + std::to_string(end_time));
  if (!charge) {
    const auto a = s.find("\n[[charges]]\n"), b = s.find("\n[[buffers]]\n");
    EXPECT_TRUE(a != std::string::npos && b != std::string::npos && a < b);
    s.erase(a, b - a);
    // Its ground-shock fit goes too (ranges are measured from the charge); it is the last table.
    const auto g = s.find("\n[ground_shock]");
    EXPECT_NE(g, std::string::npos);
    if (g != std::string::npos) s.erase(g);
  }
  if (!transmitting) replace(s, "name = \"far_soil\"\n", "name = \"far_soil\"\ntransmitting = false\n");
  return s;
}

double max_speed(const Model<2>& m) {
  double v = 0.0;
  const auto& p = m.sim->sph->p;
  for (size_t i = 0; i < p.n_real; ++i) v = std::max(v, norm(p.v[i]));
  for (size_t k = 0; k < m.fe->nodes.size(); ++k) v = std::max(v, norm(m.fe->nodes.v[k]));
  return v;
}

double buffer_kinetic(const Model<2>& m) { return m.fe->part_summary()[0].energy.kinetic; }

}  // namespace

TEST(ChargeInSoil, GeostaticBufferStartsAtRest) {
  const Params root = parse_toml_params(coarse(false, true, 0.02), "charge-in-soil (no charge)");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  // The FE buffer's initial stress: sigma_v = -int rho g dz at the element centres.
  const auto& b = model.fe->blocks[0];
  double worst = 0.0;
  for (size_t e = 0; e < b.size(); ++e) {
    Vec<2> c{};
    for (int k = 0; k < 4; ++k) c += 0.25 * model.fe->nodes.x0[b.conn[4 * e + k]];
    const double depth = -c[1];
    if (depth < 0.1) continue;
    const double sv = model.fe->element_stress(0, e)(1, 1);
    // rho varies by under 0.1 % over the depth: rho g depth with the element's own rho is
    // within 0.05 % of the integral.
    worst = std::max(worst, std::abs(sv / (-b.pt.rho[e] * 9.81 * depth) - 1.0));
  }
  const TiedInterface<2>* tie = nullptr;
  for (const auto& i : sim.interactions)
    if (auto* t = dynamic_cast<const TiedInterface<2>*>(i.get())) tie = t;
  ASSERT_NE(tie, nullptr);
  double vmax_seen = 0.0;
  while (sim.time < 0.02 * (1.0 - 1e-12)) {
    sim.step();
    vmax_seen = std::max(vmax_seen, max_speed(model));
  }
  const double vmax = max_speed(model);
  std::printf("FE sigma_v worst %.3f%% of rho g depth; tie binds %zu particles, initial residual cancelled: %.1f m/s2 "
              "(particles), %.1f m/s2 (tied nodes)\n",
              100.0 * worst, tie->bindings().size(), tie->residual_particles(), tie->residual_nodes());
  std::printf("after %.3f s (%ld cycles): max speed %.3e m/s (largest seen %.3e), energy error %.2e\n", sim.time,
              sim.cycle, vmax, vmax_seen, sim.energy_error());
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(vmax, 1e-3);
}

TEST(ChargeInSoil, BlastClosesEnergyAndLeavesThroughTheTransmittingFaces) {
  struct Result {
    double energy_error, buffer_ke, boundary_work, mound_speed, v_side, v_far;
  };
  auto run = [](bool transmitting) {
    const Params root = parse_toml_params(coarse(true, transmitting, 6.0e-3), "charge-in-soil (coarse)");
    Model<2> model = build_model<2>(root);
    auto& sim = *model.sim;
    sim.initialize();
    const auto& p = sim.sph->p;
    // Gauges: the particle nearest [0.6, -0.3] (0.6 m from the charge centre, SPH) and the FE
    // node nearest [1.0, -0.3] (1.0 m, in the buffer); peak speeds over the run.
    size_t side = 0;
    for (size_t i = 0; i < p.n_real; ++i)
      if (norm(p.x[i] - Vec<2>{0.6, -0.3}) < norm(p.x[side] - Vec<2>{0.6, -0.3})) side = i;
    const uint32_t side_id = p.id[side];
    size_t far = 0;
    for (size_t k = 0; k < model.fe->nodes.size(); ++k)
      if (norm(model.fe->nodes.x0[k] - Vec<2>{1.0, -0.3}) < norm(model.fe->nodes.x0[far] - Vec<2>{1.0, -0.3})) far = k;
    Result r{};
    while (sim.time < 6.0e-3 * (1.0 - 1e-12)) {
      sim.step();
      for (size_t i = 0; i < p.n_real; ++i)
        if (p.id[i] == side_id) r.v_side = std::max(r.v_side, norm(p.v[i]));
      r.v_far = std::max(r.v_far, norm(model.fe->nodes.v[far]));
    }
    r.energy_error = sim.energy_error();
    r.buffer_ke = buffer_kinetic(model);
    for (const auto& i : sim.interactions)
      if (i->name().rfind("transmitting", 0) == 0) r.boundary_work += i->energy().external_work;
    for (size_t i = 0; i < p.n_real; ++i)
      if (p.body[i] == 0 && p.x[i][0] < 0.1) r.mound_speed = std::max(r.mound_speed, p.v[i][1]);
    std::printf("%s faces: %ld cycles, energy error %.2e, buffer kinetic energy %.4g J, work of the transmitting faces "
                "%.4g J, soil above the charge rising at up to %.1f m/s\n",
                transmitting ? "transmitting" : "free", sim.cycle, r.energy_error, r.buffer_ke, r.boundary_work,
                r.mound_speed);
    return r;
  };
  const Result tr = run(true), fr = run(false);
  // TM 5-855-1 at R = 0.6 m and 1.0 m from 1 kg TNT (f = 1): V0 = 160 (R / W^(1/3))^(-n) ft/s.
  const double ft = 0.3048, W_lb = 1.0 / 0.45359237;
  auto tm = [&](double R, double n) { return 160.0 * std::pow(R / ft / std::cbrt(W_lb), -n) * ft; };
  std::printf("peak particle velocity at 0.6 m: %.2f m/s (TM 5-855-1, f = 1: %.1f m/s for n = 3, %.1f for n = 2.5)\n",
              tr.v_side, tm(0.6, 3.0), tm(0.6, 2.5));
  std::printf("peak particle velocity at 1.0 m: %.2f m/s (TM 5-855-1, f = 1: %.1f m/s for n = 3, %.1f for n = 2.5); "
              "attenuation exponent between them %.2f\n",
              tr.v_far, tm(1.0, 3.0), tm(1.0, 2.5), std::log(tr.v_side / tr.v_far) / std::log(1.0 / 0.6));
  std::printf("buffer kinetic energy at 6 ms, transmitting / free: %.3f\n", tr.buffer_ke / fr.buffer_ke);
  EXPECT_LT(std::abs(tr.energy_error), 0.01);
  EXPECT_LT(std::abs(fr.energy_error), 0.01);
  EXPECT_LT(tr.boundary_work, 0.0);  // energy leaves through the faces
  EXPECT_GT(tr.mound_speed, 10.0);
  EXPECT_LT(tr.buffer_ke, 0.5 * fr.buffer_ke);
}
