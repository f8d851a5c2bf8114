#include "ensemble/study_reader.hpp"

#include <stdexcept>

#include "io/hdf5_file.hpp"

namespace liq::ensemble {

StudyRecord read_study_file(const std::string& path) {
  try {
    const io::H5File file = io::H5File::open_read(path);
    const io::H5Group root = file.root();
    StudyRecord st;
    st.name = root.attr_text("name");
    const io::H5Group values = root.open_group("conditions").open_group("values");
    const io::H5Group s = root.open_group("summary").open_group("conditions");
    const auto n = s.read_longs("n"), liq = s.read_longs("liquefied"), cens = s.read_longs("censored"),
               failed = s.read_longs("failed"), limit = s.read_longs("cycle_limit"),
               flow = s.read_longs("flow_first_load"), curve = s.read_longs("curve");
    const auto method = s.read_strings("method");
    const auto NL = s.read_doubles("N_L"), NLlo = s.read_doubles("N_L_lo"), NLhi = s.read_doubles("N_L_hi");
    const auto ru = s.read_doubles("ru_peak");
    const auto crr = s.read_doubles("CRR15"), crrlo = s.read_doubles("CRR15_lo"), crrhi = s.read_doubles("CRR15_hi");
    const auto b = s.read_doubles("b"), blo = s.read_doubles("b_lo"), bhi = s.read_doubles("b_hi");
    std::vector<long> extrapolated;
    const io::H5Group curves = root.open_group("summary").open_group("curves");
    if (curves.has("CRR15_extrapolated")) extrapolated = curves.read_longs("CRR15_extrapolated");
    st.value_keys = values.children();
    std::vector<std::vector<std::string>> vals;
    for (const auto& k : st.value_keys) vals.push_back(values.read_strings(k));
    for (std::size_t c = 0; c < n.size(); ++c) {
      ConditionRecord r;
      for (std::size_t j = 0; j < st.value_keys.size(); ++j) r.values.emplace_back(st.value_keys[j], vals[j][c]);
      r.n = n[c], r.liquefied = liq[c], r.censored = cens[c], r.failed = failed[c], r.flow_first_load = flow[c];
      r.cycle_limit = limit[c];
      r.N_L = NL[c], r.N_L_lo = NLlo[c], r.N_L_hi = NLhi[c], r.method = method[c], r.ru_peak = ru[c];
      r.curve = curve[c];
      r.CRR15 = crr[c], r.CRR15_lo = crrlo[c], r.CRR15_hi = crrhi[c], r.b = b[c], r.b_lo = blo[c], r.b_hi = bhi[c];
      r.CRR15_extrapolated = r.curve >= 0 && r.curve < long(extrapolated.size()) && extrapolated[r.curve];
      st.conditions.push_back(std::move(r));
    }
    const io::H5Group t = root.open_group("replica_table");
    const auto cond = t.read_longs("condition"), pack = t.read_longs("packing"), rliq = t.read_longs("liquefied"),
               rcens = t.read_longs("censored"), rflow = t.read_longs("flow_first_load");
    const auto id = t.read_strings("id"), seed = t.read_strings("seed"), status = t.read_strings("status"),
               reason = t.read_strings("reason"), digest = t.read_strings("packing_digest");
    const auto rNL = t.read_doubles("N_L"), rru = t.read_doubles("ru_peak");
    for (std::size_t k = 0; k < id.size(); ++k)
      st.replicas.push_back({cond[k], pack[k], id[k], seed[k], status[k], reason[k], digest[k], rliq[k] != 0,
                             rcens[k] != 0, rflow[k] != 0, rNL[k], rru[k]});
    return st;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a readable study file: " + e.what());
  }
}

}  // namespace liq::ensemble
