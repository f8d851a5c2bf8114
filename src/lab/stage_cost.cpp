#include "lab/stage_cost.hpp"

#include <algorithm>
#include <cstdio>

namespace liq::lab {
namespace {

bool is_loading(const StageCost& c) { return c.stage == "cyclic loading" || c.stage == "monotonic loading"; }

}  // namespace

void open_loading_cost(ReplicaResult& r, const std::string& stage, long first_step) {
  r.cost.push_back({stage, 0, 0, 1, first_step, {}});
}

void close_loading_cost(ReplicaResult& r, long last_step) {
  if (!r.cost.empty() && is_loading(r.cost.back())) r.cost.back().steps = last_step - r.cost.back().first_step;
}

void settle_loading_wall(ReplicaResult& r) {
  if (r.cost.empty() || !is_loading(r.cost.back())) return;
  double earlier = 0;
  for (std::size_t k = 0; k + 1 < r.cost.size(); ++k) earlier += r.cost[k].wall_seconds;
  r.cost.back().wall_seconds = std::max(0.0, r.wall_seconds - earlier);
}

std::string cost_line(const ReplicaResult& r) {
  std::string s = "cost:";
  long steps = 0;
  for (std::size_t k = 0; k < r.cost.size(); ++k) {
    const StageCost& c = r.cost[k];
    char b[160];
    std::snprintf(b, sizeof b, "%s %s %ld steps %.1f s", k ? "," : "", c.stage.c_str(), c.steps, c.wall_seconds);
    s += b;
    if (!c.source.empty())
      s += " (" + c.source + ")";
    else if (c.stage == "preparation")
      s += " (" + std::to_string(c.attempts) + (c.attempts == 1 ? " attempt)" : " attempts)");
    steps += c.steps;
  }
  char b[96];
  std::snprintf(b, sizeof b, "; total %ld steps %.1f s", steps, r.wall_seconds);
  return s + b;
}

}  // namespace liq::lab
