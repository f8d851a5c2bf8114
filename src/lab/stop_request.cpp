#include "lab/stop_request.hpp"

#include <atomic>
#include <csignal>

namespace liq::lab {
namespace {

std::atomic<int> g_signal{-1};  // -1: none; 0: the deadline; else the signal number
std::atomic<long long> g_deadline{0};  // steady_clock ticks; 0: none
std::atomic<long> g_polls{0};

extern "C" void on_stop_signal(int sig) { g_signal.store(sig); }

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGUSR1, &sa, nullptr);
}

void set_deadline(std::chrono::steady_clock::time_point deadline) {
  g_deadline.store(deadline.time_since_epoch().count());
}

void request_stop(int signal) { g_signal.store(signal); }

bool stop_requested() {
  g_polls.fetch_add(1, std::memory_order_relaxed);
  if (g_signal.load(std::memory_order_relaxed) >= 0) return true;
  const long long d = g_deadline.load(std::memory_order_relaxed);
  if (d != 0 && std::chrono::steady_clock::now().time_since_epoch().count() >= d) {
    int none = -1;
    g_signal.compare_exchange_strong(none, 0);
    return true;
  }
  return false;
}

std::string stop_cause() {
  switch (g_signal.load()) {
    case -1: return "";
    case 0: return "the wall-time limit";
    case SIGTERM: return "SIGTERM";
    case SIGUSR1: return "SIGUSR1";
    default: return "signal " + std::to_string(g_signal.load());
  }
}

long polls() { return g_polls.load(std::memory_order_relaxed); }

void stop_if_requested(const char* stage) {
  if (stop_requested()) throw Interrupted(std::string("stopped by ") + stop_cause() + " in " + stage);
}

}  // namespace liq::lab
