#pragma once
// A study file read back (the layout of README.md, "Study file (HDF5)"): the per-condition
// summary and the replica table, typed. `liq summarize` prints it; calibration, the loop and
// the report read studies through it, never through their own HDF5 calls.
#include <string>
#include <utility>
#include <vector>

namespace liq::ensemble {

struct ConditionRecord {
  std::vector<std::pair<std::string, std::string>> values;  // factor key -> level
  long n = 0, liquefied = 0, censored = 0, failed = 0, flow_first_load = 0, cycle_limit = 0;
  double N_L = 0, N_L_lo = 0, N_L_hi = 0;  // cycles; NaN where no estimate
  std::string method;                      // t | censored_profile | order_statistics
  double ru_peak = 0;
  long curve = -1;  // index into the curves, -1: none
  double CRR15 = 0, CRR15_lo = 0, CRR15_hi = 0, b = 0, b_lo = 0, b_hi = 0;
  bool CRR15_extrapolated = false;
};

struct ReplicaRecord {
  long condition = 0, packing = 0;
  std::string id, seed, status, reason, packing_digest;
  bool liquefied = false, censored = false, flow_first_load = false;
  double N_L = 0, ru_peak = 0;
};

struct StudyRecord {
  std::string name;
  std::vector<std::string> value_keys;  // the factor keys, in /conditions/values order
  std::vector<ConditionRecord> conditions;
  std::vector<ReplicaRecord> replicas;
};

// Throws on a file that is not a study file, naming the file.
StudyRecord read_study_file(const std::string& path);

}  // namespace liq::ensemble
