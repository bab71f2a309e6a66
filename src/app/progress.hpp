#pragma once
// One live progress line on a terminal (rewritten in place); a plain line every few seconds
// when stdout is a file or pipe.
#include <chrono>
#include <string>

namespace bastion {

class Progress {
 public:
  /// start_time, start_cycle: where this process begins (a restart begins mid-run), so the
  /// rate and the ETA are this process's own.
  Progress(double start_time, long start_cycle, double end_time, bool quiet);
  /// Called every cycle; prints when due.
  void update(double time, double dt, long cycle, double energy_error);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double t0_, end_;
  bool quiet_, tty_;
  Clock::time_point start_, last_;
  long last_cycle_ = 0;
  bool printed_ = false;
};

}  // namespace bastion
