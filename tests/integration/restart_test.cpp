// Checkpoint and restart of one replica through `liq run` (issue 13, acceptance 1 and the
// replica faults of item 5). The quick replica at sigma_d 25 kPa liquefies at cycle 7 (~1 s per
// cycle here). A run stopped in any of these ways and resumed must give the result line and
// every record of the run never stopped, bit for bit: SIGKILL right after the checkpoint of
// cycle 1, again after that of cycle 5 and in the middle of writing that of cycle 6; a
// checkpoint that cannot be written (a full disk: the run goes on); SIGTERM in mid-cycle; a checkpoint cut short (moved aside, the replica
// starts again); a result that cannot be written (exit 4, the checkpoint kept for --resume).
// Write faults come from the durable-file layer's test hook (LIQ_FAIL_WRITE, io/durable_file.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <thread>

#include "io/hdf5_file.hpp"
#include "lab/replica_file.hpp"
#include "support/lab_fixtures.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

fs::path work_dir() {
  static const fs::path d = fresh_dir("test-restart");
  return d;
}

std::vector<std::string> liq_run(const std::string& out, std::vector<std::string> extra,
                                 const std::string& config = "quick_uncalibrated.yaml",
                                 std::vector<std::string> sets = {"loading.amplitude=25e3"}) {
  std::vector<std::string> argv = {std::string(LIQ_BINARY_DIR) + "/liq", "run", test::config_path(config), "-o", out,
                                   "--set", "cache_dir=" + test::test_cache_dir()};
  for (const auto& k : sets) argv.insert(argv.end(), {"--set", k});
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

struct Finished {
  std::string line;                           // the result line
  std::map<std::string, std::string> records; // every series and extrema dataset, as bytes
};

// The records, and every /result number but the wall times, as bytes.
Finished finished(const std::string& out, const std::string& log) {
  Finished f{last_line(read_file(log)), datasets(out, {"/series", "/extrema"})};
  const io::H5Group r = io::H5File::open_read(out).root().open_group("result");
  for (const lab::ResultField& field : lab::result_fields()) {
    const std::string name = field.name;
    if (name == "wall_seconds" || name == "seconds_per_cycle") continue;
    const double x = r.attr_double(name);
    f.records["/result/" + name] = std::string(reinterpret_cast<const char*>(&x), sizeof x);
  }
  // The cost breakdown's stages and steps (a resumed replica's count both runs; the loading
  // stage's steps need its first step from the checkpoint). The density limits' steps say
  // whether the cache had them when the run began (the first run of a new material measures
  // them), not what the replica computed: their stage is compared, not their steps.
  const io::H5Group cost = io::H5File::open_read(out).root().open_group("cost");
  for (const std::string& g : cost.children())
    f.records["/cost/" + g] =
        g == "00_density_limits" ? g : std::to_string(cost.open_group(g).attr_long("steps"));
  return f;
}

// The run never stopped, without checkpoints: today's results.
const Finished& reference() {
  static const Finished r = [] {
    const std::string out = (work_dir() / "reference.h5").string();
    EXPECT_EQ(run(liq_run(out, {"-q"}), out + ".log"), 0) << read_file(out + ".log");
    return finished(out, out + ".log");
  }();
  return r;
}

void expect_same(const Finished& ref, const Finished& f, const std::string& what) {
  EXPECT_EQ(f.line, ref.line) << what;
  ASSERT_EQ(f.records.size(), ref.records.size()) << what;
  ASSERT_GT(ref.records.size(), 50u);
  for (const auto& [k, v] : ref.records) {
    const auto it = f.records.find(k);
    ASSERT_NE(it, f.records.end()) << what << ": " << k;
    EXPECT_TRUE(it->second == v) << what << ": " << k << " differs";
  }
}

void expect_same_as_reference(const Finished& f, const std::string& what) {
  ASSERT_NE(reference().line.find("N_L=7.00"), std::string::npos) << reference().line;
  expect_same(reference(), f, what);
}

double checkpoint_cycle(const std::string& path) {
  return io::H5File::open_read(path).root().attr_double("cycle");
}

TEST(Restart, KilledAfterTheCheckpointsOfCycleOneAndFiveGivesTheSameBits) {
  const std::string out = (work_dir() / "killed.h5").string(), ckpt = out + ".checkpoint";
  // Killed right after the checkpoint of cycle 1 appears (it is renamed into place whole).
  const pid_t first = spawn(liq_run(out, {"-q", "--checkpoint-every", "1"}), out + ".1.log");
  wait_for(first, [&] { return fs::exists(ckpt); }, ckpt);
  kill(first, SIGKILL);
  EXPECT_EQ(wait_exit(first), 128 + SIGKILL);
  // Taken at the first step past cycle 1.
  EXPECT_GE(checkpoint_cycle(ckpt), 1.0);
  EXPECT_LT(checkpoint_cycle(ckpt), 1.001);
  // Resumed, and killed again right after the checkpoint of cycle 5.
  const pid_t second = spawn(liq_run(out, {"--checkpoint-every", "1", "--resume"}), out + ".2.log");
  wait_for(second, [&] { return fs::exists(ckpt) && checkpoint_cycle(ckpt) >= 5.0; }, "the checkpoint of cycle 5");
  kill(second, SIGKILL);
  wait_exit(second);
  EXPECT_NE(read_file(out + ".2.log").find("resumed from checkpoint " + ckpt + " at cycle 1.000"), std::string::npos)
      << read_file(out + ".2.log");
  // Resumed, and killed by SIGKILL in the middle of writing the checkpoint of cycle 6 (written
  // but not yet in place): the one of cycle 5 stays whole.
  setenv("LIQ_FAIL_WRITE", "1:KILL", 1);
  EXPECT_EQ(run(liq_run(out, {"--checkpoint-every", "1", "--resume"}), out + ".3.log"), 128 + SIGKILL);
  unsetenv("LIQ_FAIL_WRITE");
  EXPECT_GE(checkpoint_cycle(ckpt), 5.0);
  EXPECT_LT(checkpoint_cycle(ckpt), 5.001);
  auto partials = [&] {
    long n = 0;
    for (const auto& e : fs::directory_iterator(work_dir())) n += e.path().extension() == ".partial";
    return n;
  };
  EXPECT_EQ(partials(), 1) << "the cut-off write's temporary file";
  // Resumed again with the disk full at its first write, the checkpoint of cycle 6: a warning,
  // and the run goes on.
  setenv("LIQ_FAIL_WRITE", "1:ENOSPC", 1);
  const int rc = run(liq_run(out, {"--checkpoint-every", "1", "--resume"}), out + ".4.log");
  unsetenv("LIQ_FAIL_WRITE");
  const std::string log = read_file(out + ".4.log");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(partials(), 0) << "removed when resumed";
  EXPECT_NE(log.find("at cycle 5.000"), std::string::npos) << log;
  EXPECT_NE(log.find("warning: the checkpoint at cycle 6.000 could not be written (" + ckpt +
                     ": cannot write: No space left on device"),
            std::string::npos)
      << log;
  expect_same_as_reference(finished(out, out + ".4.log"), "killed at cycles 1, 5 and 6, resumed");
  EXPECT_FALSE(fs::exists(ckpt)) << "a finished replica's checkpoint is removed";
}

TEST(Restart, SigtermInMidCycleCheckpointsAndResumesToTheSameBitsPastAResultThatCannotBeWritten) {
  const std::string out = (work_dir() / "sigterm.h5").string(), ckpt = out + ".checkpoint";
  // A checkpoint at cycle 2 only tells the test where the loading is: 0.3 s later it is in
  // mid-cycle (~1 s per cycle here), far from liquefaction at 7.
  const pid_t pid = spawn(liq_run(out, {"--checkpoint-every", "2"}), out + ".1.log");
  wait_for(pid, [&] { return fs::exists(ckpt); }, "the checkpoint of cycle 2");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 6) << read_file(out + ".1.log");
  EXPECT_NE(read_file(out + ".1.log").find("stopped by SIGTERM"), std::string::npos) << read_file(out + ".1.log");
  EXPECT_NE(read_file(out + ".1.log").find("run the same command with --resume"), std::string::npos);
  ASSERT_TRUE(fs::exists(ckpt));
  EXPECT_FALSE(fs::exists(out)) << "an interrupted replica writes no result";
  const double at = checkpoint_cycle(ckpt);
  EXPECT_GT(at, 2.0) << "the SIGTERM's own checkpoint";
  EXPECT_LT(at, 7.0);
  EXPECT_NE(at, std::floor(at)) << "mid-cycle";

  // The checkpoint cut short (a copy cut short, a disk that lost its tail): moved aside, the
  // replica starts from the beginning (stopped once that is seen; the whole rerun is a plain run).
  fs::copy_file(ckpt, ckpt + ".kept");
  fs::resize_file(ckpt, fs::file_size(ckpt) / 2);
  const pid_t again = spawn(liq_run(out, {"--resume"}), out + ".2.log");
  wait_for(again, [&] { return read_file(out + ".2.log").find("starts from the beginning") != std::string::npos; },
           "the damaged checkpoint's line");
  kill(again, SIGKILL);
  wait_exit(again);
  EXPECT_NE(read_file(out + ".2.log").find("checkpoint " + ckpt + " is damaged (cut short"), std::string::npos)
      << read_file(out + ".2.log");
  EXPECT_TRUE(fs::exists(ckpt + ".corrupt"));
  fs::rename(ckpt + ".kept", ckpt);

  // Resumed, with the result's write failing (a device error): exit 4 naming the file, and
  // the checkpoint is kept, so nothing is lost.
  setenv("LIQ_FAIL_WRITE", "1:EIO", 1);
  const int rc = run(liq_run(out, {"--resume"}), out + ".3.log");
  unsetenv("LIQ_FAIL_WRITE");
  EXPECT_EQ(rc, 4) << read_file(out + ".3.log");
  EXPECT_NE(read_file(out + ".3.log").find("cannot write " + out + ": " + out + ": cannot write: Input/output error"),
            std::string::npos)
      << read_file(out + ".3.log");
  ASSERT_TRUE(fs::exists(ckpt));
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(run(liq_run(out, {"--resume"}), out + ".4.log"), 0) << read_file(out + ".4.log");
  EXPECT_NE(read_file(out + ".4.log").find("resumed from checkpoint"), std::string::npos);
  expect_same_as_reference(finished(out, out + ".4.log"), "SIGTERM at cycle " + std::to_string(at));
}

// The parts the quick replica does not exercise (`long`, ctest label: each variant computes its
// own density limits once, and the cylinder is the consolidation test's): the pore fluid's
// drag and lubrication (its own near-pair list) with VTK snapshots on both sides of the cut;
// partial drainage; Hertz-Mindlin; rolling resistance; rate friction; a cylinder between
// plates. Each is run whole and killed after its first checkpoint and resumed: the same bits.
struct Variant {
  const char* name;
  const char* config;
  std::vector<std::string> sets;
  const char* every;
};

TEST(RestartVariants, EachEffectLawAndGeometryResumesToTheSameBits) {
  const std::vector<std::string> quick = {"loading.amplitude=35e3", "loading.cycles=2"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), quick.begin(), quick.end());
    return more;
  };
  const std::string vtk = (work_dir() / "vtk").string();
  const std::vector<Variant> variants = {
      {"viscous_fluid", "quick_uncalibrated.yaml",
       with({"material.effects=[{effect: fluid_drag, eta: 1.3e-3}, {effect: lubrication, eta: 1.3e-3}]",
             "output.vtk_cycles=[0.25, 1.0, 1.5]", "output.vtk_dir=" + vtk}),
       "0.5"},
      {"partial_drainage", "quick_uncalibrated.yaml", with({"drainage={law: partial, permeability: 6.5e-8}"}), "0.5"},
      {"hertz_mindlin", "quick_uncalibrated.yaml",
       with({"material.contact={normal: {law: hertz, G: 3.5e9, nu: 0.25}, tangential: {law: mindlin, G: 3.5e9, "
             "nu: 0.25, mu: 0.5}, damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}, rolling: {law: none}}"}),
       "0.5"},
      {"rolling", "quick_uncalibrated.yaml", with({"material.contact.rolling={law: rrlinear, mu_r: 0.3}"}), "0.5"},
      {"rate_friction", "quick_uncalibrated.yaml",
       with({"material.contact.tangential={law: rate_friction, kappa: 1.0, mu: 0.5, a: 0.02}"}), "0.5"},
      {"cylinder", "cylinder_uncalibrated.yaml",
       {"specimen.diameter=0.070", "specimen.height=0.070", "specimen.size_scale=41",
        "specimen.relative_density=0.3", "loading.cycles=1", "output.vtk_cycles=[]"},
       "0.25"},
  };
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    const std::string whole = (work_dir() / (std::string(v.name) + "_whole.h5")).string();
    const std::string cut = (work_dir() / (std::string(v.name) + "_cut.h5")).string(), ckpt = cut + ".checkpoint";
    ASSERT_EQ(run(liq_run(whole, {"-q"}, v.config, v.sets), whole + ".log"), 0) << read_file(whole + ".log");
    const pid_t pid = spawn(liq_run(cut, {"-q", "--checkpoint-every", v.every}, v.config, v.sets), cut + ".1.log");
    wait_for(pid, [&] { return fs::exists(ckpt); }, ckpt);
    kill(pid, SIGKILL);
    wait_exit(pid);
    ASSERT_EQ(run(liq_run(cut, {"--checkpoint-every", v.every, "--resume"}, v.config, v.sets), cut + ".2.log"), 0)
        << read_file(cut + ".2.log");
    EXPECT_NE(read_file(cut + ".2.log").find("resumed from checkpoint"), std::string::npos);
    expect_same(finished(whole, whole + ".log"), finished(cut, cut + ".2.log"), v.name);
  }
}

}  // namespace
}  // namespace liq
