#include "cli/summary_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "io/hdf5_file.hpp"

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
  const io::H5File file = io::H5File::open_read(path);
  const io::H5Group root = file.root();
  const io::H5Group cond = root.open_group("conditions");
  const io::H5Group values = cond.open_group("values");
  const io::H5Group s = root.open_group("summary").open_group("conditions");
  const auto n = s.read_longs("n"), liq = s.read_longs("liquefied"), cens = s.read_longs("censored"),
             failed = s.read_longs("failed"), limit = s.read_longs("cycle_limit"),
             flow = s.read_longs("flow_first_load");
  const auto method = s.read_strings("method");
  auto col = [&](const std::string& name) { return s.read_doubles(name); };
  const auto NL = col("N_L"), NLlo = col("N_L_lo"), NLhi = col("N_L_hi");
  const auto ru = col("ru_peak");
  const auto crr = col("CRR15"), crrlo = col("CRR15_lo"), crrhi = col("CRR15_hi");
  const auto b = col("b"), blo = col("b_lo"), bhi = col("b_hi");
  const auto curve = s.read_longs("curve");
  std::vector<long> extrapolated;
  const io::H5Group curves = root.open_group("summary").open_group("curves");
  if (curves.has("CRR15_extrapolated")) extrapolated = curves.read_longs("CRR15_extrapolated");

  std::vector<std::string> keys = values.children();
  std::vector<std::vector<std::string>> vals;
  for (const auto& k : keys) vals.push_back(values.read_strings(k));

  std::ostringstream out;
  if (csv) {  // one number per column, empty where there is none
    auto num = [](double x) { return std::isfinite(x) ? g(x, "%.6g") : std::string(); };
    out << "condition";
    for (const auto& k : keys) out << "," << csv_field(k);
    out << ",n,liquefied,censored,failed,flow_first_load,N_L,N_L_lo,N_L_hi,estimate,ru_peak,CRR15,CRR15_lo,CRR15_hi,"
           "CRR15_extrapolated,b,b_lo,b_hi\n";
    for (std::size_t c = 0; c < n.size(); ++c) {
      const bool extra = curve[c] >= 0 && curve[c] < long(extrapolated.size()) && extrapolated[curve[c]];
      out << c + 1;
      for (const auto& v : vals) out << "," << csv_field(v[c]);
      out << "," << n[c] << "," << liq[c] << "," << cens[c] << "," << failed[c] << "," << flow[c] << "," << num(NL[c]) << ","
          << num(NLlo[c]) << "," << num(NLhi[c]) << "," << method[c] << "," << num(ru[c]) << "," << num(crr[c])
          << "," << num(crrlo[c]) << "," << num(crrhi[c]) << "," << (curve[c] >= 0 ? (extra ? "1" : "0") : "")
          << "," << num(b[c]) << "," << num(blo[c]) << "," << num(bhi[c]) << "\n";
    }
    return out.str();
  }
  std::vector<std::vector<std::string>> rows;  // the aligned table
  rows.push_back({"condition"});
  for (const auto& k : keys) rows[0].push_back(k);
  for (const char* h : {"n", "liquefied", "censored", "failed", "flow", "N_L [95% CI]", "estimate", "ru_peak",
                        "CRR15 [95% CI]", "b [95% CI]"})
    rows[0].push_back(h);
  for (std::size_t c = 0; c < n.size(); ++c) {
    std::vector<std::string> r = {std::to_string(c + 1)};
    for (const auto& v : vals) r.push_back(v[c]);
    r.push_back(std::to_string(n[c]));
    r.push_back(std::to_string(liq[c]));
    r.push_back(std::to_string(cens[c]));
    r.push_back(std::to_string(failed[c]));
    r.push_back(std::to_string(flow[c]));
    if (method[c] == "order_statistics" && std::isnan(NL[c]) && 2 * cens[c] > liq[c] + cens[c])  // median above the limit
      r.push_back("> " + std::to_string(limit[c]) + " [" + g(NLlo[c]) + ", " + g(NLhi[c]) + "]");
    else
      r.push_back(interval(NL[c], NLlo[c], NLhi[c]));
    r.push_back(method[c]);
    r.push_back(g(ru[c]));
    std::string cr = interval(crr[c], crrlo[c], crrhi[c]);
    if (curve[c] >= 0 && curve[c] < long(extrapolated.size()) && extrapolated[curve[c]]) cr += " (extrapolated)";
    r.push_back(cr);
    r.push_back(interval(b[c], blo[c], bhi[c]));
    rows.push_back(r);
  }
  std::vector<std::size_t> w(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t j = 0; j < r.size(); ++j) w[j] = std::max(w[j], r[j].size());
  out << root.attr_text("name") << ": " << n.size() << " conditions (N_L: cycles to liquefaction; "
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
