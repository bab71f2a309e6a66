#pragma once
// Runs command lines as child processes, at most `jobs` at once, each with its output sent to
// its own log file; returns each one's exit status (in the order given). Used by `bastion
// study` to run its cases as `bastion run` children, so one failing case cannot take the
// others down.
#include <functional>
#include <string>
#include <vector>

namespace bastion {

struct ChildJob {
  std::vector<std::string> argv;  // argv[0]: the program (a path)
  std::string log;                // stdout and stderr go here
};

/// Exit codes per job: the child's status, 128 + signal if killed, 127 if it could not start.
/// `on_done(k, code)` runs as each job ends (progress messages).
std::vector<int> run_children(const std::vector<ChildJob>& jobs, int parallel,
                              const std::function<void(size_t, int)>& on_done = {});

}  // namespace bastion
