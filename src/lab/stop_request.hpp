#pragma once
// A request to stop the replicas of this process at their next checkpoint: SIGTERM or SIGUSR1
// (a cluster's scheduler ending a job, or warning it before its limit: Slurm's
// --signal=USR1@300), or a wall-time deadline (`liq ensemble --wall-time`). The loading loop
// polls it; a replica in its cyclic stage then writes a checkpoint and ends as `interrupted`,
// one in an earlier stage ends at once (it has nothing worth keeping yet).
#include <chrono>
#include <stdexcept>
#include <string>

namespace liq::lab {

// Handlers for SIGTERM and SIGUSR1 that only record the request (async-signal-safe).
void install_stop_handlers();
void set_deadline(std::chrono::steady_clock::time_point deadline);
void request_stop(int signal);  // as the handler does; 0 = the deadline
bool stop_requested();
// What asked: "SIGTERM", "SIGUSR1", "the wall-time limit"; "" if nothing did.
std::string stop_cause();

// Thrown out of a replica that stopped on request (after its checkpoint, if it had one).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Interrupted when a stop was requested (the loops of the stages before cycling).
void stop_if_requested(const char* stage);

// How many times a stage's loop has asked whether to stop: it asks at least every thousand
// steps in every stage, so a count that stands still means a replica that makes no progress
// (a watchdog's sign of life; replica_process.hpp in the ensemble).
long polls();

}  // namespace liq::lab
