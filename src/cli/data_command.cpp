// `liq data check M.yaml` (issue 14): validates a measured data set against its schema (errors
// name file, line and key; exit 2) and lists what its numbers say about each other: the
// inconsistencies first, then what is implausible, what is not stated, what holds only within
// its rounding, and the claims that hold.
#include <cstdio>
#include <map>

#include "cli/commands.hpp"
#include "io/config_reader.hpp"
#include "io/measured_spec.hpp"
#include "loop/data_check.hpp"

namespace liq::cli {
namespace {

void print(const std::vector<loop::Finding>& findings, const std::string& verdict, const std::string& title) {
  std::size_t n = 0;
  for (const auto& f : findings) n += f.verdict == verdict;
  if (n == 0) return;
  std::printf("\n%s (%zu):\n", title.c_str(), n);
  std::size_t k = 0;
  for (const auto& f : findings) {
    if (f.verdict != verdict) continue;
    std::string at;
    for (const auto& w : f.where) at += (at.empty() ? "" : ", ") + w;
    std::printf("%3zu. [%s] %s\n     at %s\n", ++k, f.check.c_str(), f.message.c_str(), at.c_str());
  }
}

int check(const std::string& file) {
  io::MeasuredSet set;
  try {
    set = io::read_measured_set(file);
  } catch (const io::ConfigError& e) {
    std::fprintf(stderr, "liq data check: %s\n", e.what());
    return 2;
  }
  std::map<std::string, int> by_source;
  for (const auto& t : set.tests) ++by_source[t.source];
  std::string synthetic;
  if (by_source["synthetic"]) synthetic = ", " + std::to_string(by_source["synthetic"]) + " synthetic";
  std::printf("%s: '%s', %zu tests (%d lab, %d model%s), %zu plan rows, %zu model parameters, %zu claims\n",
              file.c_str(), set.name.c_str(), set.tests.size(), by_source["lab"], by_source["model"], synthetic.c_str(),
              set.plan.size(), set.parameters.size(), set.claims.size());
  const auto findings = loop::check_measured_set(set);
  print(findings, "inconsistent", "inconsistencies");
  print(findings, "implausible", "implausible against a physical bound (or a measuring error)");
  print(findings, "not stated", "not stated, but needed to compare a model with the numbers");
  print(findings, "as rounded", "consistent only within the rounding of the published numbers");
  print(findings, "holds", "checked and consistent");
  return 0;
}

}  // namespace

void add_data_command(CLI::App& app) {
  auto* data = app.add_subcommand("data", "measured data sets (configs/measured/)");
  data->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto* cmd = data->add_subcommand("check", "validate a measured data set and list its internal inconsistencies");
  cmd->add_option("file", *file, "measured data set (YAML)")->required()->check(CLI::ExistingFile);
  cmd->callback([file] {
    const int rc = check(*file);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
