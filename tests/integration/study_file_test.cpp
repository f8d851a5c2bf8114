// The study file's summaries are complete and say what they mean (issue 11, item 1): a real
// study under mpirun (CSR 0.2, 0.25, 0.3 x 2 frequencies x 2 packings of the quick replica, 3-cycle
// limit: liquefied, censored and perhaps flowed replicas), then every dataset under /summary is
// read: a numeric one without a unit fails, and so does a NaN whose row the dataset's nan_reason
// attribute does not name. The frequency changes no resolved input of the baseline model, so its
// main effect must be "not identifiable", and the CSR effect counts each replica pair once.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;

std::string read_file(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

const std::string& study_file() {
  static const std::string out = [] {
    const fs::path dir = fs::path(LIQ_BINARY_DIR) / "test-study-file";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path study = dir / "summary_fields.yaml";
    std::ofstream(study) << "name: summary_fields\nseed: 3\nbase: " << test::config_path("quick_uncalibrated.yaml")
                         << "\ncache_dir: " << test::test_cache_dir()
                         << "\npackings: 2\nset:\n  loading.cycles: 3\nfactors:\n"
                            "  loading.amplitude: [40.0e3, 50.0e3, 60.0e3]\n  loading.frequency: [1.0, 2.0]\n";
    const std::string h5 = (dir / "summary_fields.h5").string();
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    const std::string cmd = "mpirun -np 2 --mca btl self,vader " + std::string(LIQ_BINARY_DIR) + "/liq ensemble " +
                            study.string() + " -o " + h5 + " -q > " + h5 + ".log 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(h5 + ".log");
    return h5;
  }();
  return out;
}

struct Dataset {
  std::string path, unit, nan_reason;
  bool numeric = false;
  std::vector<double> values;  // numeric datasets, as double
};

std::string text_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t), H5Aclose(a);
  return s.substr(0, s.find('\0'));
}

std::vector<Dataset> summary_datasets(const std::string& file) {
  std::vector<Dataset> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Ovisit_by_name2(
      f, "/", H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t loc, const char* name, const H5O_info_t* info, void* p) -> herr_t {
        if (info->type != H5O_TYPE_DATASET || std::string(name).rfind("summary/", 0) != 0) return 0;
        Dataset d;
        d.path = name;
        const hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
        const hid_t t = H5Dget_type(ds);
        const H5T_class_t cls = H5Tget_class(t);
        d.numeric = cls == H5T_FLOAT || cls == H5T_INTEGER;
        d.unit = text_attr(ds, "unit");
        d.nan_reason = text_attr(ds, "nan_reason");
        if (d.numeric) {
          const hid_t s = H5Dget_space(ds);
          d.values.resize(std::size_t(H5Sget_simple_extent_npoints(s)));
          if (!d.values.empty()) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
          H5Sclose(s);
        }
        H5Tclose(t), H5Dclose(ds);
        static_cast<std::vector<Dataset>*>(p)->push_back(d);
        return 0;
      },
      &out, H5O_INFO_BASIC, H5P_DEFAULT);
  H5Fclose(f);
  return out;
}

// The row indices a nan_reason names: "... (conditions 0, 2); ... (elements 5)".
std::set<long> named_rows(const std::string& reason) {
  std::set<long> rows;
  const std::regex group(R"(\((?:[a-z]+s) ([0-9, ]+)\))");
  for (auto it = std::sregex_iterator(reason.begin(), reason.end(), group); it != std::sregex_iterator(); ++it) {
    std::istringstream in((*it)[1].str());
    for (std::string tok; std::getline(in, tok, ',');) rows.insert(std::stol(tok));
  }
  return rows;
}

TEST(StudyFile, EveryNumericSummaryHasAUnitAndEveryNaNAReason) {
  const auto all = summary_datasets(study_file());
  ASSERT_GT(all.size(), 100u);  // conditions, life (21 fields x 3), curves, effects
  long nans = 0;
  for (const auto& d : all) {
    if (!d.numeric) continue;
    EXPECT_FALSE(d.unit.empty()) << d.path << " has no unit";
    const std::set<long> rows = named_rows(d.nan_reason);
    for (std::size_t k = 0; k < d.values.size(); ++k)
      if (std::isnan(d.values[k])) {
        ++nans;
        EXPECT_TRUE(rows.count(long(k))) << d.path << "[" << k << "] is NaN and nan_reason does not name it: '"
                                         << d.nan_reason << "'";
      }
  }
  // Some values do not apply here (e.g. the monotonic peak q of a cyclic test): the check ran.
  EXPECT_GT(nans, 0);
}

TEST(StudyFile, LifeFieldsAreRecordFields) {
  const io::H5File f = io::H5File::open_read(study_file());
  const auto life = f.root().open_group("summary/life");
  for (const char* name : {"strong_chains", "weak_chains", "fabric_ac", "force_fabric_ac", "normal_force_an",
                           "energy_strain", "energy_slip", "energy_damping_local", "energy_boundary"})
    EXPECT_TRUE(life.has(name)) << name;
  // At N/N_L = 0 every liquefied condition has the state at the start of cycling: finite chains.
  const auto liq = f.root().open_group("summary/conditions").read_longs("liquefied");
  const auto strong = life.open_group("strong_chains").read_doubles("mean");
  for (std::size_t c = 0; c < liq.size(); ++c)
    if (liq[c] > 0) EXPECT_TRUE(std::isfinite(strong[c * 5])) << "condition " << c;
}

TEST(StudyFile, FrequencyEffectIsNotIdentifiableAndPairsAreDistinct) {
  const io::H5File f = io::H5File::open_read(study_file());
  const auto e = f.root().open_group("summary/effects");
  const auto factor = e.read_strings("factor");
  const auto identifiable = e.read_longs("identifiable"), pairs = e.read_longs("pairs"),
             identical = e.read_longs("identical_pairs"), packings = e.read_longs("packings");
  const auto change = e.read_doubles("change_lnN");
  bool saw_frequency = false, saw_amplitude = false;
  for (std::size_t k = 0; k < factor.size(); ++k) {
    if (factor[k] == "loading.frequency") {
      saw_frequency = true;
      EXPECT_EQ(identifiable[k], 0);
      EXPECT_EQ(pairs[k], 0);
      EXPECT_GT(identical[k], 0);
      EXPECT_TRUE(std::isnan(change[k]));
    }
    if (factor[k] == "loading.amplitude") {
      saw_amplitude = true;
      EXPECT_EQ(identifiable[k], 1);
      // Each packing gives one distinct replica pair per level, though the pair recurs at both
      // frequencies (counted twice before, which narrowed the interval by sqrt(2)).
      EXPECT_LE(pairs[k], 2);
      EXPECT_EQ(pairs[k], packings[k]);
      EXPECT_EQ(identical[k], 0);
    }
  }
  EXPECT_TRUE(saw_frequency);
  EXPECT_TRUE(saw_amplitude);
}

}  // namespace
}  // namespace liq
