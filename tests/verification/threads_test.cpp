// Gather-style loops: 1 and 2 OpenMP threads give bit-identical results (checksum of the final
// state, ordered by particle id).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "support/harness.hpp"

using namespace bastion;

namespace {
uint64_t run_checksum(int threads, double individual_steps = 1.0, double* evaluated = nullptr,
                      double spacing = 0.02) {
  omp_set_num_threads(threads);
  Params root = test::load_example("sedov-2d.toml");
  test::set_all_bodies(root, "spacing", spacing);
  test::set_number(test::sub(root, "run"), "end_time", 0.05);
  root.set_path("sph.individual_steps", individual_steps, SourceLoc{"test override"});
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  const auto& p = sim.sph->p;
  std::vector<size_t> order(p.n_real);
  for (size_t i = 0; i < p.n_real; ++i) order[p.id[i]] = i;
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the raw bits
  auto mix = [&h](double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) { h ^= (b >> (8 * k)) & 0xff; h *= 1099511628211ull; }
  };
  for (size_t k : order) {
    for (int d = 0; d < 2; ++d) { mix(p.x[k][d]); mix(p.v[k][d]); }
    mix(p.pt.rho[k]); mix(p.pt.e[k]); mix(p.h[k]);
  }
  mix(sim.time);
  if (evaluated) *evaluated = static_cast<double>(sim.sph->evaluations()) / static_cast<double>(sim.sph->particle_steps());
  return h;
}
}  // namespace

TEST(Threads, OneAndTwoThreadsBitIdentical) {
  const uint64_t a = run_checksum(1), b = run_checksum(2);
  std::printf("checksums: 1 thread %016llx, 2 threads %016llx\n", (unsigned long long)a, (unsigned long long)b);
  EXPECT_EQ(a, b);
}

// At 0.02 m (2 500 particles) the light loops run on one thread (core/parallel.hpp: below 8 192
// particles); at 0.01 m (10 000) every SPH loop is split between the threads.
TEST(Threads, OneAndTwoThreadsBitIdenticalAboveTheSerialGates) {
  const uint64_t a = run_checksum(1, 1.0, nullptr, 0.01), b = run_checksum(2, 1.0, nullptr, 0.01);
  std::printf("10 000 particles: checksums 1 thread %016llx, 2 threads %016llx\n", (unsigned long long)a,
              (unsigned long long)b);
  EXPECT_EQ(a, b);
}

// Individual time steps (sph/individual_steps.cpp): who is held is decided per particle from its
// own data, and the wake-ups are idempotent stores, so the threads change no bit either.
TEST(Threads, OneAndTwoThreadsBitIdenticalWithIndividualSteps) {
  double share = 1.0;
  const uint64_t a = run_checksum(1, 8.0, &share), b = run_checksum(2, 8.0);
  std::printf("individual steps: checksums 1 thread %016llx, 2 threads %016llx, %.3f of the particle-steps "
              "evaluated\n", (unsigned long long)a, (unsigned long long)b, share);
  EXPECT_EQ(a, b);
  EXPECT_LT(share, 0.9);  // the gas at rest ahead of the blast is held
}
