// The `bastion` command: run, check, estimate, keys, material, study, plot (see --help of each).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "app/keys_command.hpp"
#include "app/material_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "bastion_version.hpp"
#include "parallel/comm.hpp"

namespace {

/// Ranks the launcher says this process is one of (mpirun / srun set these), 1 outside one.
int launcher_ranks() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"})
    if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
  return 1;
}

/// Several ranks: only `bastion run` is distributed (it refuses what is not yet: run_command's
/// distribute()). Without MPI in this build, N copies would each run the whole model into the
/// same folder. Returns the exit code, or -1 to go on.
int refuse_ranks(bool run_cmd) {
  const int ranks = bastion::Comm::built_with_mpi() ? bastion::Comm::world().size() : launcher_ranks();
  if (ranks < 2) return -1;
  if (!bastion::Comm::built_with_mpi()) {
    if (run_cmd)
      fmt::print(stderr, "ERROR: bastion run started as one of {} ranks, but this bastion was built without MPI: each "
                         "rank would run the whole model into the same folder. Build with -DBASTION_MPI=ON (`make "
                         "test-mpi` makes build-mpi/), or run it without mpirun.\n", ranks);
    return run_cmd ? bastion::exit_code::bad_input : -1;
  }
  if (run_cmd) return -1;
  if (bastion::Comm::world().rank() == 0)
    fmt::print(stderr, "ERROR: only `bastion run` runs on several ranks ({} here); run this command on one.\n", ranks);
  return bastion::exit_code::bad_input;
}

}  // namespace

int main(int argc, char** argv) {
  bastion::Comm::init(&argc, &argv);
  struct Finalize {
    ~Finalize() { bastion::Comm::finalize(); }
  } finalize;
  // `bastion help [COMMAND]` is `bastion [COMMAND] --help`.
  std::vector<std::string> words(argv + 1, argv + argc);
  if (!words.empty() && words[0] == "help") {
    words.erase(words.begin());
    words.push_back("--help");
  }
  CLI::App app{"Bastion: SPH + explicit FE for buried charges, internal explosions and penetration"};
  app.require_subcommand(0, 1);
  bool version = false;
  app.add_flag("--version", version, "print the version and exit");

  bastion::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "run a scenario file (TOML)");
  run_cmd->add_option("scenario", run.scenario, "scenario file")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "output folder (default results/<scenario name>)");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 4096));
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  run_cmd->add_option("--restart", run.restart,
                      "continue the run from a checkpoint of this scenario (DIR/checkpoint.bcp); the output folder "
                      "continues where the checkpoint was written")
      ->check(CLI::ExistingFile);
  const char* set_help = "override a scenario key, e.g. --set run.end_time=1e-3 --set bodies[0].spacing=0.02 (repeatable)";
  run_cmd->add_option("--set", run.sets, set_help)->allow_extra_args(false);

  std::string check_file;
  std::vector<std::string> check_sets, estimate_sets;
  auto* check_cmd = app.add_subcommand("check", "read and check a scenario, run zero cycles, print mass and time step");
  check_cmd->add_option("scenario", check_file, "scenario file")->required()->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check_sets, set_help)->allow_extra_args(false);
  long check_probe = -1;
  check_cmd->add_option("--probe-cycles", check_probe,
                        "step at most N cycles to estimate the run's cycles (default: a few seconds of work; 0: no "
                        "probe, end_time / initial dt)")
      ->check(CLI::Range(0L, 1000000L));

  std::string estimate_file;
  auto* estimate_cmd = app.add_subcommand(
      "estimate", "print the engineering formulas for a scenario (TM 5-855-1 ground shock, Forrestal penetration)");
  estimate_cmd->add_option("scenario", estimate_file, "scenario file")->required()->check(CLI::ExistingFile);
  estimate_cmd->add_option("--set", estimate_sets, set_help)->allow_extra_args(false);

  bastion::add_keys_command(app);
  bastion::add_material_command(app);
  bastion::add_study_command(app);
  bastion::add_plot_command(app);

  try {
    std::reverse(words.begin(), words.end());  // CLI11 takes the arguments last first
    app.parse(words);
  } catch (const CLI::Success& e) {  // --help: the help, exit 0
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's callback ended with this code
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {  // a command-line mistake: bad input, like a bad key
    app.exit(e);  // prints the message and "Run with --help ..."
    return bastion::exit_code::bad_input;
  }
  if (version) {
    fmt::print("bastion {}\n", BASTION_VERSION);
    return 0;
  }
  if (const int rc = refuse_ranks(bool(*run_cmd)); rc >= 0) return rc;
  if (*run_cmd) return bastion::run_scenario(run);
  if (*check_cmd) return bastion::check_scenario(check_file, check_sets, check_probe);
  if (*estimate_cmd) return bastion::estimate_scenario(estimate_file, estimate_sets);
  for (const auto* sub : app.get_subcommands())
    if (sub->get_name() == "keys" || sub->get_name() == "material" || sub->get_name() == "study" ||
        sub->get_name() == "plot")
      return bastion::exit_code::ok;  // ran from its own callback
  fmt::print("{}", app.help());
  return 0;
}
