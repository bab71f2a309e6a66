// SPH-Lagrange contact potential (coupling/contact_potential.hpp, seed 001 section 2.2): a rigid
// steel square at 100 m/s into an elastic-plastic SPH block (examples/rigid-impact.toml).
// Checks: total momentum (SPH + rigid) conserved to 1e-6 of the initial momentum, no SPH
// particle inside the square's outline, energy balance kinetic + internal + contact closing
// within 2 %, the square slowed and the block set moving; bad [[contacts]] input names the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "coupling/contact_potential.hpp"
#include "fem/rigid_body.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {
/// The example's run to 0.1 ms with the contact's surface offset `offset` (spacings); returns the
/// closest approach of a particle centre to the square's outline over the run, m.
double rigid_impact(double offset) {
  Params root = test::load_example("rigid-impact.toml");
  test::set_number(const_cast<Params&>(*root.tables("contacts").at(0)), "offset", offset);
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const ContactPotential<2>* con = nullptr;
  for (const auto& i : sim.interactions)
    if (auto* c = dynamic_cast<const ContactPotential<2>*>(i.get())) con = c;
  if (!con) ADD_FAILURE() << "no contact";
  if (!con) return -1.0;
  RigidBody<2>* rb = nullptr;
  for (auto& b : sim.other_bodies)
    if (auto* r = dynamic_cast<RigidBody<2>*>(b.get())) rb = r;
  if (!rb) ADD_FAILURE() << "no rigid body";
  if (!rb) return -1.0;
  const Vec<2> P0 = sim.momentum();
  const double E0 = sim.energy().total();
  const double v0 = rb->velocity()[1];
  const double half = 0.01;
  double worst_dp = 0.0, worst_de = 0.0, max_contact = 0.0, min_depth = 1.0;
  size_t inside = 0;
  const double t_end = 1.0e-4;
  while (sim.time < t_end) {
    sim.step();
    const Vec<2> P = sim.momentum();
    worst_dp = std::max(worst_dp, norm(P - P0) / norm(P0));
    const EnergyReport e = sim.energy();
    worst_de = std::max(worst_de, std::abs(e.total() - E0) / E0);
    max_contact = std::max(max_contact, e.contact);
    // Particles against the square's outline (body frame).
    const auto& q = rb->orientation();
    const double ang = 2.0 * std::atan2(q[3], q[0]), c = std::cos(ang), s = std::sin(ang);
    const auto& p = sim.sph->p;
    for (size_t i = 0; i < p.n_real; ++i) {
      const Vec<2> d = p.x[i] - rb->center();
      const double u = c * d[0] + s * d[1], w = -s * d[0] + c * d[1];
      const double depth = std::max(std::abs(u), std::abs(w)) - half;  // < 0: inside
      min_depth = std::min(min_depth, depth);
      if (depth < 0.0) ++inside;
    }
  }
  const EnergyReport e = sim.energy();
  std::printf("t = %.3e s, %ld steps, pairs %zu, K = %.3e Pa/m^2\n", sim.time, sim.cycle, con->pairs(), con->stiffness());
  std::printf("momentum error %.3e, energy error %.3e (max contact energy %.3e J/m), square v %.2f -> %.2f m/s\n",
              worst_dp, worst_de, max_contact, v0, rb->velocity()[1]);
  std::printf("kinetic %.4e internal %.4e contact %.4e (E0 %.4e); closest particle to the outline %.3e m\n", e.kinetic,
              e.internal, e.contact, E0, min_depth);
  EXPECT_LT(worst_dp, 1e-6);
  EXPECT_EQ(inside, 0u);
  EXPECT_LT(worst_de, 0.02);
  EXPECT_GT(max_contact, 0.0);
  EXPECT_GT(rb->velocity()[1], v0 + 5.0);  // slowed by at least 5 m/s
  return min_depth;
}
}  // namespace

TEST(ContactPotential, RigidImpactConservesMomentumAndEnergyWithoutPenetration) { rigid_impact(0.0); }

// With the wall particles half a spacing behind the surface (offset 0.5) the particles come
// about half a spacing (2.5 mm here) nearer the outline, and still none gets inside it.
TEST(ContactPotential, SurfaceOffsetBringsTheParticlesHalfASpacingNearer) {
  const double dp = 0.0025;
  const double d0 = rigid_impact(0.0), d5 = rigid_impact(0.5);
  std::printf("closest approach: offset 0 %.3f dp, offset 0.5 %.3f dp\n", d0 / dp, d5 / dp);
  EXPECT_GT(d5, 0.0);
  EXPECT_NEAR(d0 - d5, 0.5 * dp, 0.15 * dp);
}

namespace {
std::string key_of_error(const std::string& contact) {
  std::string text = R"(
[run]
dimension = 2
end_time = 1.0e-6
[materials.al]
density = 2700.0
eos = { type = "linear", bulk_modulus = 7.0e10 }
[[bodies]]
name = "block"
material = "al"
spacing = 0.01
shape = { type = "box", min = [0.0, 0.0], max = [0.05, 0.05] }
[[rigid_bodies]]
name = "square"
density = 7850.0
mesh = { type = "block", min = [0.0, 0.07], max = [0.02, 0.09], cells = [2, 2] }
)" + contact;
  try {
    Params r = parse_toml_params(text, "bad.toml");
    Model<2> m = build_model<2>(r);
    m.sim->initialize();
  } catch (const InputError& e) {
    std::printf("InputError: %s\n", e.what());
    return e.key();
  }
  return "";
}
}  // namespace

TEST(ContactPotential, BadInputNamesTheKey) {
  EXPECT_EQ(key_of_error("[[contacts]]\nsph_body = \"block\"\nbody = \"nothing\"\n"), "contacts[0].body");
  EXPECT_EQ(key_of_error("[[contacts]]\nsph_body = \"nobody\"\nbody = \"square\"\n"), "contacts[0].sph_body");
  EXPECT_EQ(key_of_error("[[contacts]]\nsph_body = \"block\"\nbody = \"square\"\nexponent = 1.0\n"), "contacts[0].exponent");
}

TEST(ContactPotential, SphBlockOntoFePartConservesMomentum) {
  // An SPH block at 50 m/s onto an FE aluminium plate ([[parts]]): the contact acts on the
  // part's nodes as external forces, equal and opposite to the particles'. The block's volume
  // starts 1 mm above the plate (its first particles 2.25 mm), so it meets it after 20 us.
  const std::string text = R"(
[run]
dimension = 2
end_time = 6.0e-5
cfl = 0.3
[sph]
viscosity_linear = 0.2
viscosity_quadratic = 0.4
[materials.al]
density = 2700.0
eos = { type = "linear", bulk_modulus = 7.0e10 }
strength = { type = "von_mises", shear_modulus = 2.6e10, yield_stress = 3.0e8 }
[[bodies]]
name = "blob"
material = "al"
spacing = 0.0025
velocity = [0.0, -50.0]
shape = { type = "box", min = [-0.01, 0.021], max = [0.01, 0.041] }
[[parts]]
name = "plate"
material = "al"
mesh = { type = "block", min = [-0.03, 0.0], max = [0.03, 0.02], cells = [48, 16] }
[[contacts]]
sph_body = "blob"
body = "plate"
)";
  Params root = parse_toml_params(text, "fe-contact.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const Vec<2> P0 = sim.momentum();
  const double E0 = sim.energy().total();
  double worst_dp = 0.0, max_contact = 0.0;
  while (sim.time < 6.0e-5) {
    sim.step();
    worst_dp = std::max(worst_dp, norm(sim.momentum() - P0) / norm(P0));
    max_contact = std::max(max_contact, sim.energy().contact);
  }
  double pfe = 0.0;
  for (size_t n = 0; n < model.fe->nodes.size(); ++n) pfe += model.fe->nodes.m[n] * model.fe->nodes.v[n][1];
  const double de = std::abs(sim.energy().total() - E0) / E0;
  std::printf("FE part: %ld steps, momentum error %.3e, energy error %.3e, plate momentum %.3e of %.3e kg m/s/m\n",
              sim.cycle, worst_dp, de, pfe, P0[1]);
  EXPECT_LT(worst_dp, 1e-6);
  EXPECT_LT(de, 0.02);
  EXPECT_GT(max_contact, 0.0);
  EXPECT_LT(pfe, 0.1 * P0[1]);  // the plate took at least 10 % of the (downward) momentum
}
