// SPH-Lagrange contact potential at 600 m/s (issue 5): a rigid CRH-3 ogive profile (planar 2D)
// into an SPH concrete target (examples/ogive-impact.toml). At every step: no SPH particle inside
// the ogive's current outline (analytic profile in the body frame: nose arc, shank, base),
// total momentum (SPH + rigid) within 1e-6 of the initial, energy kinetic + internal + contact
// - external work within 2 % of the initial. Prints the closest approach of a particle to the
// surface (in particle spacings), the largest contact force, the errors, the projectile's
// deceleration and the tip's penetration.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "coupling/contact_potential.hpp"
#include "fem/rigid_body.hpp"
#include "geometry/ogive.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {

// Signed distance (m; < 0 inside) of the point (s, t) (s from the tip along the axis, t across)
// to the outline of the ogive profile. Exact for a convex body: distance to the nearest piece
// (nose arc of radius R centred at (L, a - R), shank line t = a, base line s = length).
double signed_distance(const OgiveSpec& g, double s, double t) {
  t = std::abs(t);
  const double a = g.radius(), R = g.crh * g.diameter, L = g.nose_length(), Lt = g.length();
  auto seg = [](double px, double py, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double w = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(px - ax - w * dx, py - ay - w * dy);
  };
  // Arc: the directions from the centre to the tip (u1) and the shoulder (u2) bound it.
  const double cx = L, cy = a - R;
  const double u1x = -L, u1y = R - a, u2x = 0.0, u2y = R, wx = s - cx, wy = t - cy;
  const double c12 = u1x * u2y - u1y * u2x;
  double d = std::min(std::hypot(s, t), std::hypot(s - L, t - a));
  if ((u1x * wy - u1y * wx) * c12 >= 0.0 && (wx * u2y - wy * u2x) * c12 >= 0.0) d = std::abs(std::hypot(wx, wy) - R);
  d = std::min(d, seg(s, t, L, a, Lt, a));
  d = std::min(d, seg(s, t, Lt, a, Lt, 0.0));
  const bool inside = s > 0.0 && s < Lt && t < g.profile_radius(s);
  return inside ? -d : d;
}

}  // namespace

namespace {
/// The 2D case; smoothing: the contact's `smoothing` key. Returns the closest approach in
/// particle spacings.
double run_2d(const std::string& smoothing) {
  const auto wall0 = std::chrono::steady_clock::now();
  Params root = test::load_example("ogive-impact.toml");
  root.tables("contacts")[0]->set("smoothing", smoothing, SourceLoc{"test override"});
  const OgiveSpec g = ogive_spec_from_params<2>(root.tables("rigid_bodies")[0]->table("mesh"), "ogive");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const ContactPotential<2>* con = nullptr;
  for (const auto& i : sim.interactions)
    if (auto* c = dynamic_cast<const ContactPotential<2>*>(i.get())) con = c;
  if (!con) { ADD_FAILURE() << "no con"; return 1e9; }
  RigidBody<2>* rb = nullptr;
  for (auto& b : sim.other_bodies)
    if (auto* r = dynamic_cast<RigidBody<2>*>(b.get())) rb = r;
  if (!rb) { ADD_FAILURE() << "no rb"; return 1e9; }
  // The mesh's mass is the profile's (per metre), nodes at half the SPH spacing on the surface.
  const double rho = 7850.0;
  EXPECT_NEAR(rb->mass() / (rho * g.volume(2)), 1.0, 1e-3);
  const double dp = 0.004;

  const Vec<2> P0 = sim.momentum();
  const double E0 = sim.energy().total();
  const Vec<2> c0 = rb->center();
  const double v0 = rb->velocity()[1];
  Vec<2> tip0{{g.tip[0], g.tip[1]}};
  double worst_dp = 0.0, worst_de = 0.0, max_contact = 0.0, max_force = 0.0, min_dist = 1.0;
  size_t inside = 0, inside_eroded = 0;
  const auto& p = sim.sph->p;
  const double t_end = 2.0e-4;
  while (sim.time < t_end) {
    sim.step();
    worst_dp = std::max(worst_dp, norm(sim.momentum() - P0) / norm(P0));
    const EnergyReport e = sim.energy();
    worst_de = std::max(worst_de, std::abs(e.total() - e.external_work - E0) / E0);
    max_contact = std::max(max_contact, e.contact);
    max_force = std::max(max_force, norm(rb->force()));
    // Particles in the body frame: d = R(-theta) (x - c) + c0, then s, t about the tip.
    const auto& q = rb->orientation();
    const double ang = 2.0 * std::atan2(q[3], q[0]), cs = std::cos(ang), sn = std::sin(ang);
    for (size_t i = 0; i < p.n_real; ++i) {
      const Vec<2> r = p.x[i] - rb->center();
      const double bx = cs * r[0] + sn * r[1] + c0[0] - tip0[0], by = -sn * r[0] + cs * r[1] + c0[1] - tip0[1];
      // Nose along -y: s = y - y_tip, t = x - x_tip.
      if (by < -3.0 * dp || by > g.length() + 3.0 * dp || std::abs(bx) > g.radius() + 3.0 * dp) continue;
      const double dist = signed_distance(g, by, bx);
      // Eroded particles are out of the calculation (no stress, no force, no contact).
      if (p.pt.status[i] & kEroded) {
        if (dist < 0.0) ++inside_eroded;
        continue;
      }
      min_dist = std::min(min_dist, dist);
      if (dist < 0.0) ++inside;
    }
  }
  const double v1 = rb->velocity()[1];
  const auto& q = rb->orientation();
  const double ang = 2.0 * std::atan2(q[3], q[0]);
  const Vec<2> rt = tip0 - c0;
  const double tip_y = rb->center()[1] - std::sin(ang) * rt[0] + std::cos(ang) * rt[1];
  const EnergyReport e = sim.energy();
  size_t eroded = 0;
  for (size_t i = 0; i < p.n_real; ++i) eroded += (p.pt.status[i] & kEroded) ? 1 : 0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("t = %.3e s, %ld steps, %zu particles, %zu ogive nodes, pairs %zu, K = %.3e Pa/m^2, wall %.1f s\n", sim.time,
              sim.cycle, p.n_real, rb->nodes.size(), con->pairs(), con->stiffness(), wall);
  std::printf("closest particle to the ogive surface %.3e m = %.3f spacings (%zu particle-steps inside; eroded: %zu "
              "of %zu particles, %zu eroded particle-steps inside)\n",
              min_dist, min_dist / dp, inside, eroded, p.n_real, inside_eroded);
  std::printf("momentum error %.3e, energy error %.3e, max contact energy %.3e J/m, max contact force %.3e N/m\n",
              worst_dp, worst_de, max_contact, max_force);
  std::printf("ogive %.1f kg/m: v %.2f -> %.2f m/s (mean deceleration %.3e m/s^2), tip penetration %.4f m, rotation %.2e rad\n",
              rb->mass(), v0, v1, (v1 - v0) / sim.time, -tip_y, ang);
  std::printf("kinetic %.4e internal %.4e contact %.4e external %.4e (E0 %.4e) J/m\n", e.kinetic, e.internal, e.contact,
              e.external_work, E0);
  EXPECT_EQ(inside, 0u);
  EXPECT_LT(worst_dp, 1e-6);
  EXPECT_LT(worst_de, 0.02);
  EXPECT_GT(max_contact, 0.0);
  EXPECT_GT(v1, v0);            // slowed
  EXPECT_GT(-tip_y, 0.08);      // the nose is in the target
  return min_dist / dp;
}
}  // namespace

TEST(ContactOgive, RigidOgiveAt600MetresPerSecondNoPenetrationMomentumEnergy) { run_2d("particle"); }

// smoothing = "average" (the node as a background particle of its own, smaller h): the same
// checks, and the particles come closer to the surface (measured 0.86 spacings against 1.38).
TEST(ContactOgive, AverageSmoothingHoldsAt600MetresPerSecondWithLessStandOff) {
  EXPECT_LT(run_2d("average"), 1.0);
}

// Coarse 3D quarter model (two symmetry planes x = 0, z = 0; ogive held on the axis): 14 s since
// the pair loops were tuned and the contact threaded (it was 133 s and ran by hand only).
// Checks the same as the 2D test, with the axial (y) momentum (the planes take x and z).
TEST(ContactOgive, QuarterModel3DAt600MetresPerSecond) {
  const double dp = 0.006, t_end = 1.2e-4;
  const std::string text = R"(
[run]
dimension = 3
end_time = 1.2e-4
cfl = 0.3
[sph]
viscosity_linear = 0.2
viscosity_quadratic = 0.4
[materials.concrete]
preset = "CONC-23MPA"
erosion = { effective_strain = 1.0e30 }
[[bodies]]
name = "target"
material = "concrete"
spacing = 0.006
shape = { type = "box", min = [0.0, -0.15, 0.0], max = [0.12, 0.0, 0.12] }
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
[[boundaries]]
type = "symmetry"
axis = "z"
position = 0.0
[[rigid_bodies]]
name = "ogive"
density = 7850.0
mesh = { type = "ogive", diameter = 0.0762, crh = 3.0, length = 0.53, tip = [0.0, 0.006, 0.0], axis = "-y", size = 0.003, quarter = true }
velocity = [0.0, -600.0, 0.0]
translation_only = true
fixed_axes = "xz"
[[contacts]]
sph_body = "target"
body = "ogive"
)";
  const auto wall0 = std::chrono::steady_clock::now();
  Params root = parse_toml_params(text, "ogive-quarter.toml");
  const OgiveSpec g = ogive_spec_from_params<3>(root.tables("rigid_bodies")[0]->table("mesh"), "ogive");
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  RigidBody<3>* rb = nullptr;
  for (auto& b : sim.other_bodies)
    if (auto* r = dynamic_cast<RigidBody<3>*>(b.get())) rb = r;
  ASSERT_NE(rb, nullptr);
  EXPECT_NEAR(rb->mass() / (7850.0 * g.volume(3)), 1.0, 1e-2);
  const double P0 = sim.momentum()[1], E0 = sim.energy().total(), v0 = rb->velocity()[1];
  const double tip_offset = g.tip[1] - rb->center()[1];
  double worst_dp = 0.0, worst_de = 0.0, max_force = 0.0, min_dist = 1.0;
  size_t inside = 0;
  const auto& p = sim.sph->p;
  while (sim.time < t_end) {
    sim.step();
    worst_dp = std::max(worst_dp, std::abs(sim.momentum()[1] - P0) / std::abs(P0));
    const EnergyReport e = sim.energy();
    worst_de = std::max(worst_de, std::abs(e.total() - e.external_work - E0) / E0);
    max_force = std::max(max_force, norm(rb->force()));
    const double tip_y = rb->center()[1] + tip_offset;
    for (size_t i = 0; i < p.n_real; ++i) {
      const double s = p.x[i][1] - tip_y, t = std::hypot(p.x[i][0] - g.tip[0], p.x[i][2] - g.tip[2]);
      if (s < -3.0 * dp || s > g.length() + 3.0 * dp || t > g.radius() + 3.0 * dp) continue;
      const double dist = signed_distance(g, s, t);
      min_dist = std::min(min_dist, dist);
      if (dist < 0.0) ++inside;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("3D quarter: %ld steps, %zu particles, %zu ogive nodes, wall %.1f s\n", sim.cycle, p.n_real, rb->nodes.size(), wall);
  std::printf("closest particle %.3e m = %.3f spacings (%zu particle-steps inside); axial momentum error %.3e, energy error %.3e\n",
              min_dist, min_dist / dp, inside, worst_dp, worst_de);
  std::printf("ogive (quarter) %.3f kg: v %.2f -> %.2f m/s, max contact force %.3e N, tip penetration %.4f m\n", rb->mass(), v0,
              rb->velocity()[1], max_force, -(rb->center()[1] + tip_offset));
  EXPECT_EQ(inside, 0u);
  EXPECT_LT(worst_dp, 1e-6);
  EXPECT_LT(worst_de, 0.02);
}
