// The `bastion` command: run, check, estimate, keys, material, study, plot (see --help of each).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "app/keys_command.hpp"
#include "app/material_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "bastion_version.hpp"

int main(int argc, char** argv) {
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
