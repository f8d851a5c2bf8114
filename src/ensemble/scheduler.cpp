#include "ensemble/scheduler.hpp"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "ensemble/precision.hpp"
#include "ensemble/replica_process.hpp"
#include "io/replica_spec.hpp"
#include "lab/stop_request.hpp"

namespace liq::ensemble {
namespace {

constexpr int kTagRequest = 11, kTagTask = 12;
constexpr auto kPoll = std::chrono::milliseconds(20);

// Waits for a request by testing and sleeping: Open MPI's blocking calls busy-poll a core.
void sleep_wait(MPI_Request& rq) {
  for (int done = 0;;) {
    MPI_Test(&rq, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(kPoll);
  }
}

// How a replica's run ended, as a worker reports it to rank 0.
enum Ended : long { kNotStored = 0, kStored = 1, kInterrupted = 2 };

// Runs one replica in its own process (from its checkpoint, if it has one); the process
// stores it. One that crashed, hung or could not start is stored here as failed, with why.
Ended execute(const StudyPlan& plan, const ReplicaStore& store, const ReplicaTask& t, const EnsembleSettings& s) {
  if (lab::stop_requested()) return kInterrupted;  // handed out just before the stop was seen
  const ProcessOutcome o =
      run_replica_process(plan.study.base, t.overrides, store, t.id, {s.checkpoint_every, s.watchdog_seconds, s.threads});
  if (!s.quiet && o.kind != ProcessOutcome::interrupted)
    std::fprintf(stderr, "ensemble: replica %s %s after %.1f s%s%s\n", t.id.c_str(),
                 o.kind == ProcessOutcome::stored ? "stored" : "failed", o.seconds, o.detail.empty() ? "" : ": ",
                 o.detail.c_str());
  if (o.kind == ProcessOutcome::stored) return kStored;
  if (o.kind == ProcessOutcome::interrupted) return kInterrupted;
  if (o.kind == ProcessOutcome::not_stored || o.kind == ProcessOutcome::not_started) {
    std::fprintf(stderr, "liq ensemble: replica %s: cannot store its result in %s: %s\n", t.id.c_str(),
                 store.path(t.id).c_str(), o.detail.c_str());
    return kNotStored;
  }
  lab::ReplicaResult r;
  r.status = "failed";
  r.stage = o.kind == ProcessOutcome::bad_config ? "configuration" : "process";
  r.reason = o.detail;
  r.wall_seconds = o.seconds;
  try {
    store.put(t.id, t.spec, r);
    return kStored;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liq ensemble: replica %s: cannot store its result in %s: %s\n", t.id.c_str(),
                 store.path(t.id).c_str(), e.what());
    return kNotStored;
  }
}

struct Outcome {
  bool ok = false;  // stored, with status ok
  double seconds = 0;
};

class Scheduler {
 public:
  Scheduler(const StudyPlan& plan, const ReplicaStore& store, bool retry_failed) : plan_(plan), store_(store) {
    store_.remove_partials();
    for (const std::string& id : store_.verified()) reused_.insert(id);  // a damaged file runs again
    if (retry_failed)
      for (auto it = reused_.begin(); it != reused_.end();)
        it = store_.get(*it).status == "ok" ? std::next(it) : reused_.erase(it);
    decided_.assign(plan.conditions.size(), !plan.study.precision.enabled);
    count_.assign(plan.conditions.size(), plan.first_stage);
    for (const std::string& id : reused_) note_finished(id, true);
    for (std::size_t c = 0; c < plan.conditions.size(); ++c) try_decide(long(c));
  }

  // The next replica to run, or -1 when none is ready now.
  long next() {
    long best = -1;
    double best_cost = -1;
    std::set<std::string> seen;
    for (std::size_t c = 0; c < plan_.conditions.size(); ++c)
      for (long k = 0; k < count_[c]; ++k) {
        const ReplicaTask& t = plan_.task(long(c), k);
        if (outcome_.count(t.id) || running_.count(t.id) || !seen.insert(t.id).second) continue;
        const double cost = expected_seconds(t);
        if (cost > best_cost) best = t.index, best_cost = cost;
      }
    return best;
  }
  void start(long task) { running_.insert(plan_.tasks[task].id); }
  void finish(long task, Ended ended) {
    const std::string& id = plan_.tasks[task].id;
    running_.erase(id);
    if (ended == kInterrupted) {  // checkpointed; a resumed study continues it
      ++interrupted_;
      return;
    }
    ++computed_;
    note_finished(id, ended == kStored);
    try_decide(plan_.tasks[task].condition);
  }
  bool all_done() const {
    if (!running_.empty()) return false;
    for (bool d : decided_)
      if (!d) return false;
    for (std::size_t c = 0; c < plan_.conditions.size(); ++c)
      for (long k = 0; k < count_[c]; ++k)
        if (!outcome_.count(plan_.task(long(c), k).id)) return false;
    return true;
  }
  std::size_t running() const { return running_.size(); }
  bool calibrated() const { return prior_done_ > 0; }

  EnsembleReport report() const {
    EnsembleReport r;
    std::set<std::string> ids;
    for (std::size_t c = 0; c < plan_.conditions.size(); ++c)
      for (long k = 0; k < count_[c]; ++k) {
        ++r.needed;
        ids.insert(plan_.task(long(c), k).id);
      }
    r.distinct = long(ids.size());
    for (const auto& id : ids) {
      r.reused += reused_.count(id) ? 1 : 0;
      auto it = outcome_.find(id);
      if (it != outcome_.end() && !it->second.ok) ++r.failed;
    }
    r.computed = computed_;
    r.interrupted = interrupted_;
    return r;
  }
  // Seconds of work left, spread over `slots` ranks (a rough figure for the progress line).
  double remaining_seconds(int slots) const {
    double s = 0;
    std::set<std::string> seen;
    for (std::size_t c = 0; c < plan_.conditions.size(); ++c) {
      const long n = decided_[c] ? count_[c] : plan_.per_condition;  // undecided: at most the cap
      for (long k = 0; k < n; ++k) {
        const ReplicaTask& t = plan_.task(long(c), k);
        if (outcome_.count(t.id) || !seen.insert(t.id).second) continue;
        s += (running_.count(t.id) ? 0.5 : 1.0) * expected_seconds(t);
      }
    }
    return s / std::max(1, slots);
  }

 private:
  void note_finished(const std::string& id, bool stored) {
    Outcome o;
    if (stored) {
      try {
        const lab::ReplicaResult r = store_.get(id);
        o.ok = r.status == "ok";
        o.seconds = r.wall_seconds;
        results_[id] = r;
      } catch (const std::exception&) {
        // unreadable: counted failed, and the study file says so
      }
    }
    outcome_[id] = o;
    for (const ReplicaTask& t : plan_.tasks)
      if (t.id == id && o.seconds > 0) measured_[t.condition].push_back(o.seconds), prior_done_ += t.expected_cost;
    if (o.seconds > 0) seconds_done_ += o.seconds;
  }
  void try_decide(long c) {
    if (decided_[c]) return;
    std::vector<lab::ReplicaResult> pilots;
    for (long k = 0; k < plan_.first_stage; ++k) {
      const std::string& id = plan_.task(c, k).id;
      auto it = results_.find(id);
      if (!outcome_.count(id)) return;  // a pilot still to run
      lab::ReplicaResult r;
      if (it == results_.end())
        r.status = "failed";
      else
        r = it->second;
      pilots.push_back(r);
    }
    count_[c] = replicas_for(plan_, pilots);
    decided_[c] = true;
  }
  double expected_seconds(const ReplicaTask& t) const {
    auto it = measured_.find(t.condition);
    if (it != measured_.end() && !it->second.empty()) {
      double s = 0;
      for (double x : it->second) s += x;
      return s / double(it->second.size());
    }
    const double per_unit = prior_done_ > 0 ? seconds_done_ / prior_done_ : 1.0;
    return t.expected_cost * per_unit;
  }

  const StudyPlan& plan_;
  const ReplicaStore& store_;
  std::set<std::string> reused_, running_;
  std::map<std::string, Outcome> outcome_;
  std::map<std::string, lab::ReplicaResult> results_;
  std::map<long, std::vector<double>> measured_;
  std::vector<bool> decided_;
  std::vector<long> count_;
  long computed_ = 0, interrupted_ = 0;
  double seconds_done_ = 0, prior_done_ = 0;
};

// Rank 0's own replicas run on this thread; the main thread hands them over through here.
class LocalWorker {
 public:
  LocalWorker(const StudyPlan& plan, const ReplicaStore& store, const EnsembleSettings& settings)
      : thread_([this, &plan, &store, settings] {
          for (;;) {
            long task;
            {
              std::unique_lock lock(m_);
              cv_.wait(lock, [this] { return assigned_ >= 0 || stop_; });
              if (stop_) return;
              task = assigned_;
            }
            const Ended ended = execute(plan, store, plan.tasks[task], settings);
            std::lock_guard lock(m_);
            assigned_ = -1;
            finished_ = task;
            ended_ = ended;
          }
        }) {}
  ~LocalWorker() {
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  bool idle() {
    std::lock_guard lock(m_);
    return assigned_ < 0 && finished_ < 0;
  }
  void assign(long task) {
    {
      std::lock_guard lock(m_);
      assigned_ = task;
    }
    cv_.notify_all();
  }
  // The task it finished since the last call, or -1.
  long take_finished(Ended& ended) {
    std::lock_guard lock(m_);
    const long t = finished_;
    finished_ = -1;
    ended = ended_;
    return t;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  long assigned_ = -1, finished_ = -1;
  Ended ended_ = kStored;
  bool stop_ = false;
  std::thread thread_;
};

EnsembleReport schedule(const StudyPlan& plan, const ReplicaStore& store, MPI_Comm comm, int size,
                        const EnsembleSettings& settings) {
  const bool quiet = settings.quiet;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Scheduler s(plan, store, settings.retry_failed);
  {
    const EnsembleReport r = s.report();
    if (!quiet)
      std::fprintf(stderr, "ensemble: %zu conditions, %ld replicas planned (%ld distinct), %ld already finished, %d ranks\n",
                   plan.conditions.size(), r.needed, r.distinct, r.reused, size);
  }
  std::vector<int> idle;  // worker ranks waiting for a task
  LocalWorker local(plan, store, settings);
  double last_print = -1e9;
  for (;;) {
    bool progressed = false;
    for (int flag = 1; flag;) {
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, comm, &flag, &st);
      if (!flag) break;
      long msg[2];
      MPI_Recv(msg, 2, MPI_LONG, st.MPI_SOURCE, kTagRequest, comm, MPI_STATUS_IGNORE);
      if (msg[0] >= 0) s.finish(msg[0], Ended(msg[1]));
      idle.push_back(st.MPI_SOURCE);
      progressed = true;
    }
    Ended ended;
    if (const long t = local.take_finished(ended); t >= 0) {
      s.finish(t, ended);
      progressed = true;
    }
    const bool stopping = lab::stop_requested();  // no replica starts; running ones checkpoint
    if (stopping && s.running() == 0 && int(idle.size()) == size - 1 && local.idle()) break;
    while (!stopping && !idle.empty()) {
      const long t = s.next();
      if (t < 0) break;
      s.start(t);
      MPI_Send(&t, 1, MPI_LONG, idle.back(), kTagTask, comm);
      idle.pop_back();
    }
    if (!stopping && local.idle())
      if (const long t = s.next(); t >= 0) {
        s.start(t);
        local.assign(t);
      }
    if (s.all_done() && int(idle.size()) == size - 1 && local.idle()) break;
    if (!quiet && (progressed ? elapsed() - last_print > 2 : elapsed() - last_print > 30)) {
      last_print = elapsed();
      const EnsembleReport r = s.report();
      char eta[48] = "after the first replica";  // until then the cost prior has no unit
      if (s.calibrated()) std::snprintf(eta, sizeof eta, "~%.0f s", s.remaining_seconds(size));
      std::fprintf(stderr, "ensemble: %ld/%ld done (%ld reused), %zu running, %ld failed; elapsed %.0f s, to finish %s\n",
                   r.reused + r.computed, r.distinct, r.reused, s.running(), r.failed, elapsed(), eta);
    }
    if (!progressed) std::this_thread::sleep_for(kPoll);
  }
  const long stop = -1;
  for (int rank : idle) MPI_Send(&stop, 1, MPI_LONG, rank, kTagTask, comm);
  EnsembleReport r = s.report();
  r.wall_seconds = elapsed();
  if (!s.all_done()) r.stopped_by = lab::stop_cause();
  return r;
}

void work(const StudyPlan& plan, const ReplicaStore& store, MPI_Comm comm, const EnsembleSettings& settings) {
  long msg[2] = {-1, 0};
  for (;;) {
    MPI_Send(msg, 2, MPI_LONG, 0, kTagRequest, comm);
    long task = -1;
    MPI_Request rq;
    MPI_Irecv(&task, 1, MPI_LONG, 0, kTagTask, comm, &rq);
    sleep_wait(rq);
    if (task < 0) return;
    msg[0] = task;
    msg[1] = execute(plan, store, plan.tasks[task], settings);
  }
}

}  // namespace

EnsembleReport run_ensemble(const StudyPlan& plan, const ReplicaStore& store, MPI_Comm comm,
                            const EnsembleSettings& settings) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  EnsembleReport r;
  if (rank == 0)
    r = schedule(plan, store, comm, size, settings);
  else
    work(plan, store, comm, settings);
  sleeping_barrier(comm);
  return r;
}

void sleeping_barrier(MPI_Comm comm) {
  MPI_Request rq;
  MPI_Ibarrier(comm, &rq);
  sleep_wait(rq);
}

std::vector<std::vector<long>> replicas_in_use(const StudyPlan& plan, const ReplicaStore& store) {
  std::vector<std::vector<long>> out(plan.conditions.size());
  for (std::size_t c = 0; c < plan.conditions.size(); ++c) {
    long n = plan.first_stage;
    if (plan.study.precision.enabled) {
      std::vector<lab::ReplicaResult> pilots;
      for (long k = 0; k < plan.first_stage; ++k) {
        const std::string& id = plan.task(long(c), k).id;
        lab::ReplicaResult r;
        if (store.has(id))
          r = store.get(id);
        else
          r.status = "failed";
        pilots.push_back(r);
      }
      n = replicas_for(plan, pilots);
    }
    for (long k = 0; k < n; ++k) out[c].push_back(plan.task(long(c), k).index);
  }
  return out;
}

}  // namespace liq::ensemble
