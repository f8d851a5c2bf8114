#pragma once
// Each subcommand registers itself on the application; its callback runs the command.
#include <CLI/CLI.hpp>

namespace liq::cli {
void add_bench_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_ensemble_command(CLI::App& app);
void add_summarize_command(CLI::App& app);
void add_list_command(CLI::App& app);
void add_data_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_loop_command(CLI::App& app);
void add_synth_command(CLI::App& app);
}
