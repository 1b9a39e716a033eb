#include "sim/stop_signals.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <ctime>

namespace ovoid::stop {

namespace {
// A signal handler may only touch lock-free atomics.
std::atomic<int> first{0};
std::atomic<int> changes{0};
std::atomic<long long> last_change_ns{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<long long>::is_always_lock_free,
              "signal handlers need lock-free atomics");

const int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

long long monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

extern "C" void on_stop_signal(int sig) {
  const int saved_errno = errno;
  const long long now = monotonic_ns();
  const int before = changes.load();
  const Action a = on_signal(before, static_cast<double>(now - last_change_ns.load()) * 1e-9);
  if (a == Action::end_now) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  } else if (a != Action::ignore) {
    if (a == Action::stop) first.store(sig);
    last_change_ns.store(now);
    changes.store(before + 1);
  }
  errno = saved_errno;
}
}  // namespace

Action on_signal(int changes_before, double seconds_since_last_change) {
  if (changes_before == 0) return Action::stop;
  if (seconds_since_last_change < kGraceSeconds) return Action::ignore;
  return changes_before == 1 ? Action::cut_short : Action::end_now;
}

void install() {
  first.store(0);
  changes.store(0);
  last_change_ns.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals) sigaddset(&sa.sa_mask, s);  // one handler at a time
  sa.sa_flags = SA_RESTART;  // a write in progress goes on rather than fail with EINTR
  for (int s : kSignals) sigaction(s, &sa, nullptr);
}

void release() {
  for (int s : kSignals) std::signal(s, SIG_DFL);
}

int first_signal() { return first.load(); }
bool requested() { return changes.load(std::memory_order_relaxed) >= 1; }
bool cut_short() { return changes.load(std::memory_order_relaxed) >= 2; }

const char* name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

}  // namespace ovoid::stop
