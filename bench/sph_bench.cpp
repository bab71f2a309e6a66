// SPH particle-steps per second: an elastic steel block of about 1e5 particles in 2D and 3D
// (the strength path: Jaumann, artificial stress, corrected gradients), 1 and 2 threads.
// Run: build/bench/sph_bench   (items_per_second = particle-steps per second, all threads)
// Every variant runs the same steps from the same start (a fixed iteration count, not a minimum
// time): the cost of a step grows as the block meets the wall and its tensile zones switch the
// artificial stress on, so a timed minimum let the faster variant run into dearer steps and
// understated the thread speed-up (1.52x where the same steps give 1.9x).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <omp.h>

#include "bench_support.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

namespace {
template <int D>
void BM_ElasticBlock(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const double spacing = D == 2 ? 1.0 / 316 : 1.0 / 46;
  const double skin = state.range(1) / 100.0;
  Params root = parse_toml_params(bench::block_scenario(D, spacing, skin), "bench.toml");
  Model<D> model = build_model<D>(root);
  auto& sim = *model.sim;
  sim.initialize();
  for (int k = 0; k < 3; ++k) sim.step();  // warm-up
  const size_t n = sim.sph->p.n_real;
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["particles"] = static_cast<double>(n);
  state.counters["per_core"] = benchmark::Counter(static_cast<double>(state.iterations() * n) / state.range(0),
                                                  benchmark::Counter::kIsRate);
}
}  // namespace

// Arguments: threads, Verlet skin in percent of the support.
BENCHMARK(BM_ElasticBlock<2>)->Args({1, 15})->Args({2, 15})->Args({1, 8})->Unit(benchmark::kMillisecond)->Iterations(80)->UseRealTime();
BENCHMARK(BM_ElasticBlock<3>)->Args({1, 15})->Args({2, 15})->Args({1, 8})->Unit(benchmark::kMillisecond)->Iterations(16)->UseRealTime();
BENCHMARK_MAIN();
