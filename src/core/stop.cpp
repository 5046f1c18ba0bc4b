#include "core/stop.hpp"

#include <csignal>
#include <ctime>
#include <mutex>

namespace animat::stop {

namespace {
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<long long> g_first_ns{0};  // CLOCK_MONOTONIC time of the first signal
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
              std::atomic<long long>::is_always_lock_free);

long long monotonic_ns() {  // clock_gettime is async-signal-safe (POSIX.1-2008)
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

std::mutex g_mu;  // guards the scope count and the saved dispositions (never the handler)
int g_scopes = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_stop_signal(int sig) {
  const long long now = monotonic_ns();
  if (g_requested.load()) {
    // The same stop delivered twice within kRepeatWindowNs is one stop: coreutils `timeout`
    // signals its child and then its whole process group, so the child gets SIGTERM twice.
    if (sig == g_signal.load() && now - g_first_ns.load() < kRepeatWindowNs) return;
    // A later second signal: act as if we had never caught it.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
  g_first_ns.store(now);
  g_requested.store(true);
}
}  // namespace

void enter() {
  std::lock_guard<std::mutex> lock(g_mu);
  if (g_scopes++ > 0) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // blocking reads and writes of the finalisation carry on
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

void leave() {
  std::lock_guard<std::mutex> lock(g_mu);
  if (--g_scopes > 0) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>& flag() { return g_requested; }
bool requested() { return g_requested.load(std::memory_order_relaxed); }
int signal_number() { return g_signal.load(); }
int exit_code() {
  const int s = signal_number();
  return s ? 128 + s : 0;
}

void request(int signal_number) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
  g_first_ns.store(monotonic_ns());
  g_requested.store(true);
}

}  // namespace animat::stop
