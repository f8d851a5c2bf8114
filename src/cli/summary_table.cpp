#include "cli/summary_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "ensemble/study_reader.hpp"

namespace liq::cli {
namespace {

std::string g(double x, const char* f = "%.3g") {
  if (!std::isfinite(x)) return std::isinf(x) ? (x > 0 ? "inf" : "-inf") : "-";
  char b[48];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

std::string interval(double v, double lo, double hi, const char* f = "%.3g") {
  if (!std::isfinite(v) && !std::isfinite(lo)) return "-";
  return g(v, f) + " [" + g(lo, f) + ", " + g(hi, f) + "]";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string summary_table(const std::string& path, bool csv) {
  const ensemble::StudyRecord st = ensemble::read_study_file(path);
  const auto& keys = st.value_keys;
  std::ostringstream out;
  if (csv) {  // one number per column, empty where there is none
    auto num = [](double x) { return std::isfinite(x) ? g(x, "%.6g") : std::string(); };
    out << "condition";
    for (const auto& k : keys) out << "," << csv_field(k);
    out << ",n,liquefied,censored,failed,flow_first_load,N_L,N_L_lo,N_L_hi,estimate,ru_peak,CRR15,CRR15_lo,CRR15_hi,"
           "CRR15_extrapolated,b,b_lo,b_hi\n";
    for (std::size_t c = 0; c < st.conditions.size(); ++c) {
      const ensemble::ConditionRecord& r = st.conditions[c];
      out << c + 1;
      for (const auto& v : r.values) out << "," << csv_field(v.second);
      out << "," << r.n << "," << r.liquefied << "," << r.censored << "," << r.failed << "," << r.flow_first_load << ","
          << num(r.N_L) << "," << num(r.N_L_lo) << "," << num(r.N_L_hi) << "," << r.method << "," << num(r.ru_peak)
          << "," << num(r.CRR15) << "," << num(r.CRR15_lo) << "," << num(r.CRR15_hi) << ","
          << (r.curve >= 0 ? (r.CRR15_extrapolated ? "1" : "0") : "") << "," << num(r.b) << "," << num(r.b_lo) << ","
          << num(r.b_hi) << "\n";
    }
    return out.str();
  }
  std::vector<std::vector<std::string>> rows;  // the aligned table
  rows.push_back({"condition"});
  for (const auto& k : keys) rows[0].push_back(k);
  for (const char* h : {"n", "liquefied", "censored", "failed", "flow", "N_L [95% CI]", "estimate", "ru_peak",
                        "CRR15 [95% CI]", "b [95% CI]"})
    rows[0].push_back(h);
  for (std::size_t c = 0; c < st.conditions.size(); ++c) {
    const ensemble::ConditionRecord& x = st.conditions[c];
    std::vector<std::string> r = {std::to_string(c + 1)};
    for (const auto& v : x.values) r.push_back(v.second);
    for (long k : {x.n, x.liquefied, x.censored, x.failed, x.flow_first_load}) r.push_back(std::to_string(k));
    if (x.method == "order_statistics" && std::isnan(x.N_L) && 2 * x.censored > x.liquefied + x.censored)
      r.push_back("> " + std::to_string(x.cycle_limit) + " [" + g(x.N_L_lo) + ", " + g(x.N_L_hi) + "]");  // median above the limit
    else
      r.push_back(interval(x.N_L, x.N_L_lo, x.N_L_hi));
    r.push_back(x.method);
    r.push_back(g(x.ru_peak));
    r.push_back(interval(x.CRR15, x.CRR15_lo, x.CRR15_hi) + (x.CRR15_extrapolated ? " (extrapolated)" : ""));
    r.push_back(interval(x.b, x.b_lo, x.b_hi));
    rows.push_back(r);
  }
  std::vector<std::size_t> w(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t j = 0; j < r.size(); ++j) w[j] = std::max(w[j], r[j].size());
  out << st.name << ": " << st.conditions.size() << " conditions (N_L: cycles to liquefaction; "
      << "t = geometric mean, censored_profile = censored log-normal, order_statistics = sample median "
      << "with its distribution-free interval (> limit: more than half censored; - : half censored); "
      << "flow: liquefied before the first load reversal, kept out of N_L)\n";
  for (const auto& r : rows) {
    for (std::size_t j = 0; j < r.size(); ++j) {
      out << r[j] << std::string(w[j] - r[j].size(), ' ') << (j + 1 < r.size() ? "  " : "");
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace liq::cli
