// Whole-case benchmarks: the cost of a step where users feel it, with the split by stage.
//   forrestal3d  the Forrestal penetration example (3D quarter, RHT concrete, rigid ogive,
//                contact potential) at 1.5x its spacing (about 6 300 particles)
//   charge2d     the buried charge example (2D axisymmetric SPH sand + TNT in an FE buffer,
//                tie, transmitting faces, gravity) at the test's 20 mm / 10 mm
//   culvert2d    the seed 000 culvert example (plane strain: SPH sand + TNT, FE soil, RHT
//                concrete, co-noded rebar, tie, transmitting faces, gravity) at its own resolution
//                (16 188 particles, 22 034 elements)
//   block2d      sph_bench's elastic-plastic steel block (about 1e5 particles, a wall), 2D
//   block3d      the same in 3D (about 1e5 particles)
//   feimpact3d   a steel Taylor bar of 20 x 20 x 120 hexes on a rigid wall (quarter, 200 m/s)
// Each reports points (particles + elements) x steps per second of wall time and per CPU second
// (the machine may be shared: the CPU rate is the steadier one at one thread), and the split.
// Run: build/bench/case_bench [case|all] [threads] [steps]
#include <omp.h>

#include <cstdlib>
#include <cstring>

#include "bench_support.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

namespace {

std::string forrestal_text() {
  std::string s = bench::read_example("forrestal-penetration.toml");
  bench::replace(s, "spacing = 0.029783", "spacing = 0.044675");  // 0.685 / 15.33
  bench::replace(s, "end_time = 1.2e-2", "end_time = 1.0");
  return s;
}

std::string charge_text() {
  std::string s = bench::read_example("charge-in-soil.toml");
  bench::replace(s, "spacing = 0.01                 # m", "spacing = 0.02                 # m");
  bench::replace(s, "spacing = 0.005                # m", "spacing = 0.01                 # m");
  bench::replace(s, "end_time = 6.0e-3", "end_time = 1.0");
  return s;
}

std::string culvert_text() {
  std::string s = bench::read_example("seed000/culvert.toml");
  bench::replace(s, "end_time = 0.04", "end_time = 1.0");
  return s;
}

std::string fe_impact_text() {
  return R"(
[run]
dimension = 3
end_time = 1.0
[materials.steel]
density = 7850.0
eos = { type = "linear", bulk_modulus = 1.6e11 }
strength = { type = "von_mises", shear_modulus = 8.0e10, yield_stress = 5.0e8 }
[[parts]]
name = "bar"
material = "steel"
mesh = { type = "block", min = [0.0, 0.0, 0.0], max = [0.005, 0.005, 0.03], cells = [20, 20, 120] }
velocity = [0.0, 0.0, -200.0]
[[boundaries]]
type = "symmetry"
part = "bar"
nodes = "xmin"
axis = "x"
[[boundaries]]
type = "symmetry"
part = "bar"
nodes = "ymin"
axis = "y"
[[boundaries]]
type = "symmetry"
part = "bar"
nodes = "zmin"
axis = "z"
)";
}

template <int D>
void run_case(const char* name, const std::string& text, int threads, int steps) {
  omp_set_num_threads(threads);
  Model<D> model = build_model<D>(parse_toml_params(text, std::string(name) + ".toml"));
  auto& sim = *model.sim;
  sim.initialize();
  for (int k = 0; k < 3; ++k) sim.step();  // warm-up: lists, first re-sort
  size_t points = sim.sph ? sim.sph->p.n_real : 0;
  if (model.fe) points += model.fe->element_count();
  StepTimes t;
  sim.phase_times = &t;
  const double w0 = omp_get_wtime(), c0 = bench::cpu_seconds();
  for (int k = 0; k < steps; ++k) sim.step();
  const double wall = omp_get_wtime() - w0, cpu = bench::cpu_seconds() - c0;
  sim.phase_times = nullptr;
  const double ps = static_cast<double>(points) * steps;
  fmt::print("{:12s} threads {} points {:7d} steps {:4d}: {:6.3f} M point-steps/s wall, {:6.3f} M per CPU s "
             "(cpu/wall {:.2f}); {}\n",
             name, threads, points, steps, 1e-6 * ps / wall, 1e-6 * ps / cpu, cpu / wall, bench::split(t));
  fmt::print("{:12s} {}\n", "", bench::split_ms(t));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 100;
  if (which == "all" || which == "forrestal3d") run_case<3>("forrestal3d", forrestal_text(), threads, steps);
  if (which == "all" || which == "charge2d") run_case<2>("charge2d", charge_text(), threads, steps);
  if (which == "all" || which == "culvert2d") run_case<2>("culvert2d", culvert_text(), threads, steps);
  if (which == "all" || which == "block2d") run_case<2>("block2d", bench::block_scenario(2, 1.0 / 316), threads, steps);
  if (which == "all" || which == "block3d") run_case<3>("block3d", bench::block_scenario(3, 1.0 / 46), threads, steps);
  if (which == "all" || which == "feimpact3d") run_case<3>("feimpact3d", fe_impact_text(), threads, steps);
  return 0;
}
