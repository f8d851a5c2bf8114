// The `liq` executable: one binary, one subcommand per task (CLI11).
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "liq/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"liq: DEM virtual cyclic triaxial tests of silty sand liquefaction"};
  app.set_version_flag("--version", std::string("liq ") + liq::kVersion);
  app.require_subcommand(1);
  liq::cli::add_bench_command(app);
  liq::cli::add_run_command(app);
  liq::cli::add_ensemble_command(app);
  liq::cli::add_summarize_command(app);
  liq::cli::add_list_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
