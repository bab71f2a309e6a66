#pragma once
// SIGINT / SIGTERM during a run: the handler only records the signal; the time loop looks at it
// after each step, writes the last output and a checkpoint and stops with ERROR TERMINATION.
// A second signal of the same kind ends the process at once (the handler is one-shot).
namespace bastion {

/// Install the one-shot handlers for SIGINT and SIGTERM.
void install_stop_signals();
/// The signal received since install_stop_signals(), 0 if none.
int stop_signal();
/// "SIGINT", "SIGTERM".
const char* signal_name(int sig);

}  // namespace bastion
