// `liq list`: every contact law (per slot) and every particle effect the binary knows, with
// each parameter's unit, valid range, default and physical prior, so a study's keys can be
// looked up without reading the source.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "dem/effect.hpp"
#include "dem/models/registry.hpp"
#include "io/drainage_laws.hpp"

namespace liq::cli {
namespace {

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

void print_params(const std::vector<dem::ParamInfo>& params,
                  const std::vector<dem::OptionInfo>& options) {
  if (params.empty() && options.empty()) std::printf("      (no parameters)\n");
  for (const auto& p : params) {
    const std::string range = "[" + number(p.min) + ", " + number(p.max) + "]";
    const std::string def = p.required ? "required" : "default " + number(p.default_value);
    const std::string prior =
        p.has_prior() ? "prior [" + number(p.prior_lo) + ", " + number(p.prior_hi) + "]"
                      : "no prior";
    std::printf("      %-8s %-8s %-18s %-14s %-18s %s\n", p.key.c_str(),
                p.unit.empty() ? "-" : p.unit.c_str(), range.c_str(), def.c_str(),
                prior.c_str(), p.doc.c_str());
  }
  for (const auto& o : options) {
    std::string choices;
    for (const auto& c : o.choices) choices += (choices.empty() ? "" : " | ") + c;
    std::printf("      %-8s option   %s (default %s): %s\n", o.key.c_str(), choices.c_str(),
                o.choices.front().c_str(), o.doc.c_str());
  }
}

void run_list() {
  std::printf("contact laws (YAML: material.contact.<slot>: {law: <name>, <key>: <value>})\n");
  for (dem::Slot slot : {dem::Slot::normal, dem::Slot::damping, dem::Slot::tangential,
                         dem::Slot::rolling}) {
    std::printf("  %s\n", dem::slot_name(slot));
    for (const auto& law : dem::registered_laws()) {
      if (law.slot != slot) continue;
      std::printf("    %s%s\n", law.name.c_str(),
                  law.reads_clock ? "   (reads the physical clock: the loading rate matters)" : "");
      print_params(law.params, law.options);
    }
  }
  std::printf("drainage laws (YAML: drainage: {law: <name>, <key>: <value>}; default undrained)\n");
  for (const auto& d : io::drainage_laws()) {
    std::printf("    %s%s: %s\n", d.name.c_str(),
                d.reads_clock ? "   (reads the physical clock: the loading rate matters)" : "",
                d.doc.c_str());
    print_params(d.params, {});
  }
  std::printf("particle effects\n");
  for (const auto& e : dem::registered_effects()) {
    std::printf("    %s%s\n", e.name.c_str(),
                e.reads_clock ? "   (reads the physical clock: the loading rate matters)" : "");
    print_params(e.params, {});
  }
}

}  // namespace

void add_list_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "contact laws and effects, with their parameters");
  cmd->callback([] { run_list(); });
}

}  // namespace liq::cli
