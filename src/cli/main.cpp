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
  liq::cli::add_data_command(app);
  liq::cli::add_calibrate_command(app);
  liq::cli::add_loop_command(app);
  liq::cli::add_synth_command(app);
  liq::cli::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return app.exit(e);  // a command's own documented exit code (3, 4, ...)
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; every other parse error (a missing file, an unknown option, a
    // value out of range) is bad input: the documented 2, not CLI11's own codes (105, 106...).
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}
