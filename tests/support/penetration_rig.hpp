#pragma once
// Constant-speed penetration rig (issue 10): the Forrestal nose (76.2 mm, CRH 3, rigid, held on
// the axis) is pushed into an SPH concrete block at a fixed speed and the steady axial force on
// it is measured, beside Forrestal's cavity-expansion resistance pi a^2 (S fc + N* rho V^2).
// The speed is held by a projectile of 10^5 times steel's density (it loses well under 1 % of
// its speed), so the contact force is the target's resistance at that speed.
// Geometry: quarter model (symmetry x = 0, z = 0) of a block 2 W wide, free front face, with
// mirror planes also at x = W and z = W (a periodic array of shots 2 W apart: lateral
// confinement by images instead of a large free cylinder, which is what makes the block cheap).
// The force is averaged while the tip goes from depth z0 to z1 (the nose is 0.126 m long), and
// the artificial viscosity's share is the viscous heating power sum m_i de_visc_i over the
// work rate F V of the nose over the same window.
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "analysis/engineering_formulas.hpp"
#include "coupling/contact_potential.hpp"
#include "fem/rigid_body.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"

namespace bastion::test {

struct RigCase {
  double spacing = 0.019;       // m, SPH particle spacing
  double speed = 200.0;         // m/s
  double half_width = 0.20;     // m, W
  double depth = 0.36;          // m, block length along the shot
  double z0 = 0.16, z1 = 0.24;  // m, tip depths of the averaging window
  std::string sph_extra;        // lines added to [sph] (viscosity keys)
  std::string material_extra;   // lines added to [materials.concrete]
};

struct RigResult {
  double force = 0.0;        // N, mean axial force on the whole nose (4 x quarter)
  double force_sd = 0.0;     // N, standard deviation of the force samples in the window
  double viscous_share = 0.0;  // viscous heating power / (F V)
  double forrestal = 0.0;    // N, pi a^2 (S fc + N* rho V^2)
  double v_loss = 0.0;       // relative speed loss over the run
  size_t particles = 0;
  long steps = 0;
};

inline RigResult run_rig(const RigCase& c) {
  const double a = 0.0381;
  const std::string text = fmt::format(R"(
[run]
dimension = 3
end_time = {end}
cfl = 0.3
[sph]
{sph}
[materials.concrete]
preset = "CONC-23MPA"
{mat}
[[bodies]]
name = "target"
material = "concrete"
spacing = {dp}
shape = {{ type = "box", min = [0.0, {ymin}, 0.0], max = [{w}, 0.0, {w}] }}
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
[[boundaries]]
type = "symmetry"
axis = "z"
position = 0.0
[[boundaries]]
type = "symmetry"
axis = "x"
position = {w}
[[boundaries]]
type = "symmetry"
axis = "z"
position = {w}
[[rigid_bodies]]
name = "nose"
density = 7.85e8
mesh = {{ type = "ogive", diameter = 0.0762, crh = 3.0, length = 0.2, tip = [0.0, {tip}, 0.0], axis = "-y", size = {node}, quarter = true }}
velocity = [0.0, {v}, 0.0]
translation_only = true
fixed_axes = "xz"
[[contacts]]
sph_body = "target"
body = "nose"
)",
                                       fmt::arg("end", (c.z1 + c.spacing) / c.speed), fmt::arg("sph", c.sph_extra),
                                       fmt::arg("mat", c.material_extra), fmt::arg("dp", c.spacing),
                                       fmt::arg("ymin", -c.depth), fmt::arg("w", c.half_width),
                                       fmt::arg("tip", c.spacing), fmt::arg("node", 0.5 * c.spacing),
                                       fmt::arg("v", -c.speed));
  Params root = parse_toml_params(text, "penetration-rig.toml");
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  RigidBody<3>* rb = nullptr;
  for (auto& b : sim.other_bodies)
    if (auto* r = dynamic_cast<RigidBody<3>*>(b.get())) rb = r;
  if (!rb) throw std::runtime_error("rig: no rigid body");
  auto& sph = *sim.sph;
  const double tip_offset = c.spacing - rb->center()[1];
  const double v0 = rb->velocity()[1];
  double fsum = 0.0, f2sum = 0.0, wsum = 0.0, visc_work = 0.0, nose_work = 0.0;
  RigResult r;
  while (true) {
    const double t_before = sim.time;
    sim.step();
    const double dt = sim.time - t_before;
    const double tip = -(rb->center()[1] + tip_offset);
    if (tip > c.z1) break;
    if (tip < c.z0) continue;
    const double f = 4.0 * rb->force()[1];  // whole nose (quarter model), N, resisting -y motion
    fsum += f * dt;
    f2sum += f * f * dt;
    wsum += dt;
    double pv = 0.0;
    for (size_t i = 0; i < sph.p.n_real; ++i) pv += sph.p.m[i] * sph.p.de_visc[i];
    visc_work += 4.0 * pv * dt;
    nose_work += f * std::abs(rb->velocity()[1]) * dt;
  }
  r.force = fsum / wsum;
  r.force_sd = std::sqrt(std::max(0.0, f2sum / wsum - r.force * r.force));
  r.viscous_share = visc_work / nose_work;
  r.v_loss = 1.0 - rb->velocity()[1] / v0;
  r.particles = sph.p.n_real;
  r.steps = sim.cycle;
  ForrestalInput fin;
  fin.crh = 3.0;
  fin.diameter = 2.0 * a;
  fin.fc = 23.0e6;
  fin.density = 2314.0;  // kg/m3, CONC-23MPA (porous)
  fin.mass = 13.0;
  fin.velocity = c.speed;
  const ForrestalResult fr = forrestal_penetration(fin);
  r.forrestal = M_PI * a * a * (fr.s * fin.fc + fr.n_star * fin.density * c.speed * c.speed);
  return r;
}

inline void print_rig(const RigCase& c, const RigResult& r) {
  std::printf("rig dp %.4f m (a/dp %.2f) V %5.0f m/s: F %.4e N (sd %.1e), viscous share %.3f, Forrestal %.4e N, "
              "F/Forrestal %.3f; %zu particles, %ld steps, speed loss %.1e\n",
              c.spacing, 0.0381 / c.spacing, c.speed, r.force, r.force_sd, r.viscous_share, r.forrestal,
              r.force / r.forrestal, r.particles, r.steps, r.v_loss);
  std::fflush(stdout);
}

}  // namespace bastion::test
