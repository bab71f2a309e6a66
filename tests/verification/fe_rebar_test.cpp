// A co-noded rebar (2-node trusses on a line of the block's nodes) in an elastic concrete block
// pulled apart: uniform strain eps, so composite-section theory holds exactly,
//   N_steel = E_s A_s eps,  F_concrete = E_c A_c eps,  N_steel / F = E_s A_s / (E_s A_s + E_c A_c)
// (A_c the whole block section: the bar shares nodes, it does not displace concrete). The block
// starts with the homogeneous velocity field of uniaxial tension (v = G x, G = eps_dot
// diag(-nu, -nu, 1) about the centre) and the end faces keep their axial velocity (FE-B's
// velocity boundary), so no wave disturbs the test. Within 2%. Also the rebar-by-node-set form.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fe_support.hpp"

using namespace bastion;

namespace {
// The elastic concrete (E_c 30 GPa, nu_c 0.2) and steel of every test here, as scenario tables.
std::string materials_text(double Kc, double Gc) {
  return fmt::format(R"([materials.concrete]
density = 2400.0
eos = {{ type = "linear", bulk_modulus = {} }}
strength = {{ type = "elastic", shear_modulus = {} }}
[materials.steel]
density = 7850.0
eos = {{ type = "linear", bulk_modulus = 1.6e11 }}
strength = {{ type = "elastic", shear_modulus = 8.0e10 }}
)",
                     Kc, Gc);
}

struct Result {
  double N = 0.0, Fc = 0.0, eps = 0.0;
};

Result pull(const std::string& rebar_table) {
  fe_test::Threads threads(1);
  const double Kc = 16.6667e9, Gc = 12.5e9;  // E_c = 30 GPa, nu_c = 0.2
  const double nu = (3 * Kc - 2 * Gc) / (2 * (3 * Kc + Gc));
  const double rate = 1.0;  // 1/s
  const std::string text = fmt::format(R"(
[run]
dimension = 3
end_time = 2.0e-4
{materials}[[parts]]
name = "block"
material = "concrete"
mesh = {{ type = "block", min = [0.0, 0.0, 0.0], max = [0.2, 0.2, 1.0], cells = [4, 4, 20] }}
initial_velocity_field = {{ type = "linear", velocity = [{vx0}, {vx0}, {vz0}], gradient = [[{gl}, 0, 0], [0, {gl}, 0], [0, 0, {g}]] }}
[[parts]]
name = "bar"
material = "steel"
{rebar}
[[boundaries]]
type = "velocity"
part = "block"
nodes = "zmin"
axis = "z"
value = {vz0}
[[boundaries]]
type = "velocity"
part = "block"
nodes = "zmax"
axis = "z"
value = {vz1}
)",
                                       fmt::arg("materials", materials_text(Kc, Gc)), fmt::arg("vx0", nu * rate * 0.1),
                                       fmt::arg("vz0", -0.5 * rate), fmt::arg("vz1", 0.5 * rate), fmt::arg("gl", -nu * rate),
                                       fmt::arg("g", rate), fmt::arg("rebar", rebar_table));
  Model<3> model = fe_test::build_text<3>(text);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  const auto& fe = *model.fe;
  Result r;
  size_t nt = 0, nc = 0;
  double zmin = 1e9, zmax = -1e9;
  for (const auto& b : fe.blocks) {
    if (b.type == ElementType::Truss2) {
      for (size_t e = 0; e < b.size(); ++e, ++nt) r.N += b.axial[e];
    } else {
      for (size_t e = 0; e < b.size(); ++e, ++nc) r.Fc += b.pt.s[e][2] - b.pt.p[e];
    }
  }
  for (size_t i = 0; i < fe.nodes.size(); ++i) {
    zmin = std::min(zmin, fe.nodes.x[i][2]);
    zmax = std::max(zmax, fe.nodes.x[i][2]);
  }
  EXPECT_EQ(nt, 20u);
  r.N /= nt;
  r.Fc = r.Fc / nc * 0.2 * 0.2;
  r.eps = (zmax - zmin) / 1.0 - 1.0;
  return r;
}

void check(const Result& r, const char* label) {
  const double Es = 9 * 1.6e11 * 8e10 / (3 * 1.6e11 + 8e10), Ec = 30e9, As = 3.14e-4, Ac = 0.04;
  const double N_th = Es * As * r.eps, share_th = Es * As / (Es * As + Ec * Ac);
  const double share = r.N / (r.N + r.Fc);
  std::printf("rebar (%s): eps %.4e, bar force %.5g N (E_s A_s eps = %.5g, %+.3f%%), concrete %.5g N (E_c A_c eps = "
              "%.5g), bar share %.5f (theory %.5f, %+.3f%%)\n",
              label, r.eps, r.N, N_th, 100 * (r.N / N_th - 1), r.Fc, Ec * Ac * r.eps, share, share_th,
              100 * (share / share_th - 1));
  EXPECT_NEAR(r.N / N_th, 1.0, 0.02);
  EXPECT_NEAR(share / share_th, 1.0, 0.02);
}
}  // namespace

TEST(FeRebar, CoNodedBarCarriesCompositeShareLines) {
  check(pull(R"(rebar = { host = "block", area = 3.14e-4, lines = [ { from = [0.1, 0.1, 0.0], to = [0.1, 0.1, 1.0] } ] })"),
        "lines");
}

// Plane strain: a bar along the block's bottom edge given as the node set "ymin"; the concrete
// then has the plane-strain modulus E_c / (1 - nu_c^2) and contracts by nu_c / (1 - nu_c).
TEST(FeRebar, PlaneStrainBarFromNodeSet) {
  fe_test::Threads threads(1);
  const double Kc = 16.6667e9, Gc = 12.5e9;
  const double nu = (3 * Kc - 2 * Gc) / (2 * (3 * Kc + Gc));
  const double Ec = 9 * Kc * Gc / (3 * Kc + Gc), Ecp = Ec / (1 - nu * nu);
  const std::string text = fmt::format(R"(
[run]
dimension = 2
end_time = 2.0e-4
{materials}[[parts]]
name = "block"
material = "concrete"
mesh = {{ type = "block", min = [0.0, 0.0], max = [1.0, 0.2], cells = [20, 4] }}
initial_velocity_field = {{ type = "linear", velocity = [-0.5, 0.0], gradient = [[1.0, 0], [0, {gl}]] }}
[[parts]]
name = "bar"
material = "steel"
rebar = {{ host = "block", area = 1.57e-3, node_set = "ymin" }}
[[boundaries]]
type = "velocity"
part = "block"
nodes = "xmin"
axis = "x"
value = -0.5
[[boundaries]]
type = "velocity"
part = "block"
nodes = "xmax"
axis = "x"
value = 0.5
)",
                                       fmt::arg("materials", materials_text(Kc, Gc)), fmt::arg("gl", -nu / (1 - nu)));
  Model<2> model = fe_test::build_text<2>(text);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  const auto& fe = *model.fe;
  double N = 0.0, Fc = 0.0, xmin = 1e9, xmax = -1e9;
  size_t nt = 0, nc = 0;
  for (const auto& b : fe.blocks)
    for (size_t e = 0; e < b.size(); ++e) {
      if (b.type == ElementType::Truss2) { N += b.axial[e]; ++nt; }
      else { Fc += b.pt.s[e][0] - b.pt.p[e]; ++nc; }
    }
  for (const auto& x : fe.nodes.x) { xmin = std::min(xmin, x[0]); xmax = std::max(xmax, x[0]); }
  ASSERT_EQ(nt, 20u);
  N /= nt;
  Fc = Fc / nc * 0.2;
  const double eps = xmax - xmin - 1.0;
  const double Es = 9 * 1.6e11 * 8e10 / (3 * 1.6e11 + 8e10), As = 1.57e-3;
  const double share = N / (N + Fc), share_th = Es * As / (Es * As + Ecp * 0.2);
  std::printf("rebar (plane strain, node set): bar force %.5g N/m (E_s A_s eps = %.5g, %+.3f%%), bar share %.5f "
              "(theory %.5f, %+.3f%%)\n",
              N, Es * As * eps, 100 * (N / (Es * As * eps) - 1), share, share_th, 100 * (share / share_th - 1));
  EXPECT_NEAR(N / (Es * As * eps), 1.0, 0.02);
  EXPECT_NEAR(share / share_th, 1.0, 0.02);
}

// Axisymmetric: a concrete tube (r 2.0-2.2 m, 1 m long) with a ring of meridional bars on its
// inner face (1.57e-3 m2 per metre of circumference), pulled along its axis in uniaxial stress
// (v_r = -nu eps_dot r, so the hoop rate is -nu eps_dot as the radial one). Per radian the bars
// carry E_s A_s eps r_bar and the concrete E_c eps (r_o^2 - r_i^2) / 2; the bar's force per
// metre of circumference is E_s A_s eps. Its mass per radian is rho_s A_s L r_bar. The end
// face's nodal forces (per radian) add up to both, which checks the bars' r_c factor.
TEST(FeRebar, AxisymmetricMeridionalBarsCarryTheirShare) {
  fe_test::Threads threads(1);
  const double Kc = 16.6667e9, Gc = 12.5e9;
  const double nu = (3 * Kc - 2 * Gc) / (2 * (3 * Kc + Gc));
  const double Ec = 9 * Kc * Gc / (3 * Kc + Gc);
  const std::string text = fmt::format(R"(
[run]
dimension = 2
axisymmetric = true
end_time = 2.0e-4
{materials}[[parts]]
name = "tube"
material = "concrete"
mesh = {{ type = "block", min = [2.0, 0.0], max = [2.2, 1.0], cells = [4, 20] }}
initial_velocity_field = {{ type = "linear", velocity = [0.0, -0.5], gradient = [[{gl}, 0], [0, 1.0]] }}
[[parts]]
name = "bar"
material = "steel"
rebar = {{ host = "tube", area = 1.57e-3, node_set = "xmin" }}
[[boundaries]]
type = "velocity"
part = "tube"
nodes = "ymin"
axis = "y"
value = -0.5
[[boundaries]]
type = "velocity"
part = "tube"
nodes = "ymax"
axis = "y"
value = 0.5
)",
                                       fmt::arg("materials", materials_text(Kc, Gc)), fmt::arg("gl", -nu));
  Model<2> model = fe_test::build_text<2>(text);
  auto& sim = *model.sim;
  const auto& fe = *model.fe;
  double m_bar = 0.0;
  for (const auto& b : fe.blocks)
    if (b.type == ElementType::Truss2)
      for (size_t e = 0; e < b.size(); ++e) m_bar += b.mass[e];
  const double As = 1.57e-3;
  EXPECT_NEAR(m_bar / (7850.0 * As * 1.0 * 2.0), 1.0, 1e-12);  // kg per radian
  sim.initialize();
  sim.advance_to();
  double N = 0.0, Fc = 0.0, zmin = 1e9, zmax = -1e9;
  size_t nt = 0;
  for (const auto& b : fe.blocks)
    for (size_t e = 0; e < b.size(); ++e) {
      if (b.type == ElementType::Truss2) { N += b.axial[e]; ++nt; }
      else Fc += (b.pt.s[e][1] - b.pt.p[e]) * b.vol[e];  // sigma_zz r_c A: N per radian times the length
    }
  for (const auto& x : fe.nodes.x) { zmin = std::min(zmin, x[1]); zmax = std::max(zmax, x[1]); }
  ASSERT_EQ(nt, 20u);
  N /= nt;
  const double eps = zmax - zmin - 1.0;
  Fc /= (zmax - zmin);
  const double Es = 9 * 1.6e11 * 8e10 / (3 * 1.6e11 + 8e10);
  const double Ac = 0.5 * (2.2 * 2.2 - 2.0 * 2.0);  // m2 per radian
  const double share = N * 2.0 / (N * 2.0 + Fc), share_th = Es * As * 2.0 / (Es * As * 2.0 + Ec * Ac);
  // Internal forces on the end face (the velocity boundary holds them): -(bars + concrete).
  model.fe->rates(0.0);  // the staged forces reuse a staged rates()' geometry (the run's steps keep none)
  model.fe->internal_forces(0.0);
  double f_end = 0.0;
  for (size_t i = 0; i < fe.nodes.size(); ++i)
    if (fe.nodes.x0[i][1] == 1.0) f_end += fe.nodes.f[i][1];
  const double f_th = -(Es * As * 2.0 + Ec * Ac) * eps;
  std::printf("rebar (axisymmetric): end-face force %.5g N/rad (theory %.5g, %+.3f%%)\n", f_end, f_th,
              100 * (f_end / f_th - 1));
  EXPECT_NEAR(f_end / f_th, 1.0, 0.005);  // without the r_c factor: -2.4 %
  std::printf("rebar (axisymmetric): bar force %.5g N/m (E_s A_s eps = %.5g, %+.3f%%), bar share %.5f (theory %.5f, "
              "%+.3f%%)\n",
              N, Es * As * eps, 100 * (N / (Es * As * eps) - 1), share, share_th, 100 * (share / share_th - 1));
  EXPECT_NEAR(N / (Es * As * eps), 1.0, 0.02);
  EXPECT_NEAR(share / share_th, 1.0, 0.02);
}
