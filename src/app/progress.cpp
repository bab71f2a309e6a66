#include "app/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace bastion {

Progress::Progress(double start_time, long start_cycle, double end_time, bool quiet)
    : t0_(start_time), end_(end_time), quiet_(quiet), tty_(isatty(fileno(stdout))), start_(Clock::now()), last_(start_),
      last_cycle_(start_cycle) {}

void Progress::update(double time, double dt, long cycle, double energy_error) {
  if (quiet_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.25 : 5.0)) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = (cycle - last_cycle_) / since;
  const double frac = end_ > 0 ? time / end_ : 0.0;
  const double done = end_ > t0_ ? (time - t0_) / (end_ - t0_) : 0.0;  // of this process's share
  const double eta = done > 0 ? elapsed * (1.0 - done) / done : 0.0;
  const std::string line = fmt::format("t = {:.4e} s ({:5.1f}%)  dt = {:.3e} s  {:.0f} cycles/s  ETA {:.0f} s  energy error {:+.2e}",
                                       time, 100.0 * frac, dt, rate, eta, energy_error);
  if (tty_) fmt::print("\r{:<110}", line);
  else fmt::print("{}\n", line);
  std::fflush(stdout);
  printed_ = true;
  last_ = now;
  last_cycle_ = cycle;
}

void Progress::finish() {
  if (tty_ && printed_) fmt::print("\n");
}

}  // namespace bastion
