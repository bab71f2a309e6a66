// Cost that grows as N: the elastic steel block of sph_bench (strength, artificial stress,
// corrected gradients, a wall) at N, 2N, 4N and 8N particles, each size in a fresh process
// (fork), so its resident memory is its own. Prints the wall and CPU time per step, their growth
// per doubling, and the resident bytes per particle (after initialise + steps; peak too).
// Run: build/bench/scaling_bench DIM N0 [threads] [steps]     e.g. scaling_bench 2 250000 1 5
#include <fmt/format.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_support.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

namespace {

struct Result {
  double n = 0, wall = 0, cpu = 0, rss = 0, peak = 0;
};

template <int D>
Result measure(double n_target, int steps) {
  Result r;
  const double rss0 = bench::resident_bytes();
  const double spacing = std::pow(n_target, -1.0 / D);
  Model<D> model = build_model<D>(parse_toml_params(bench::block_scenario(D, spacing), "scaling.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  for (int k = 0; k < 2; ++k) sim.step();
  const double w0 = omp_get_wtime(), c0 = bench::cpu_seconds();
  for (int k = 0; k < steps; ++k) sim.step();
  r.wall = (omp_get_wtime() - w0) / steps;
  r.cpu = (bench::cpu_seconds() - c0) / steps;
  r.n = static_cast<double>(sim.sph->p.n_real);
  r.rss = bench::resident_bytes() - rss0;
  r.peak = bench::resident_bytes(true) - rss0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  // Without arguments (make bench): 2D from 62 500 particles.
  const int dim = argc > 1 ? std::atoi(argv[1]) : 2;
  const double n0 = argc > 2 ? std::atof(argv[2]) : 62500.0;
  if ((dim != 2 && dim != 3) || !(n0 >= 1.0)) {
    std::fprintf(stderr, "usage: scaling_bench DIM N0 [threads] [steps]   (DIM 2 or 3)\n");
    return 2;
  }
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 5;
  omp_set_num_threads(threads);
  std::vector<Result> res;
  for (int k = 0; k < 4; ++k) {
    int fd[2];
    if (pipe(fd) != 0) return 1;
    const pid_t pid = fork();
    if (pid == 0) {
      close(fd[0]);
      const double n = n0 * (1 << k);
      const Result r = dim == 2 ? measure<2>(n, steps) : measure<3>(n, steps);
      if (write(fd[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
      _exit(0);
    }
    close(fd[1]);
    Result r;
    const bool ok = read(fd[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!ok) {
      std::fprintf(stderr, "size %d failed\n", k);
      return 1;
    }
    res.push_back(r);
    const Result& p = res.size() > 1 ? res[res.size() - 2] : r;
    fmt::print("{}D threads {} N {:9.0f}: {:8.4f} s/step wall, {:8.4f} CPU s/step, growth x{:.2f} wall x{:.2f} CPU "
               "(N x{:.2f}); {:6.0f} B/particle resident, {:6.0f} peak\n",
               dim, threads, r.n, r.wall, r.cpu, r.wall / p.wall, r.cpu / p.cpu, r.n / p.n, r.rss / r.n, r.peak / r.n);
    std::fflush(stdout);
  }
  return 0;
}
