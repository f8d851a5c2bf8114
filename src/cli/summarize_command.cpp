// `liq summarize study.h5 [--csv]`: the study's summary table (issue 4).
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/summary_table.hpp"

namespace liq::cli {

void add_summarize_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("summarize", "print a study file's summary table");
  cmd->add_option("study", *file, "study HDF5 file written by `liq ensemble`")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--csv", *csv, "comma-separated values instead of aligned columns");
  cmd->callback([file, csv] {
    try {
      std::fputs(summary_table(*file, *csv).c_str(), stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "liq summarize: %s: %s\n", file->c_str(), e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace liq::cli
