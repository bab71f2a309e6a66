#pragma once
// `bastion study STUDY.toml [--jobs N]` (io/study_file.hpp) and `bastion plot RESULT_DIR`.
#include <CLI/CLI.hpp>

namespace bastion {

void add_study_command(CLI::App& app);
void add_plot_command(CLI::App& app);

}  // namespace bastion
