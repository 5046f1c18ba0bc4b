// Stopping on SIGINT and SIGTERM alike. Long commands (run, bg, experiment) enter a StopScope;
// while one lives, either signal only sets a flag that their loops poll, so they end at the next
// tick, finalise every file up to that moment and exit with 128 + the signal (130 for SIGINT,
// 143 for SIGTERM: main.cpp). A second signal while the first is being handled restores the
// default action and re-raises it, so a stuck program can still be killed by pressing Ctrl-C
// twice (it then leaves `.partial` files, as SIGKILL does). A repeat of the first signal within
// kRepeatWindowNs counts as the same stop: `timeout` sends SIGTERM to its child and then to its
// process group, so a program run under it receives the signal twice at once.
//
// The flag is never cleared: once a stop is requested the program is ending. The handler only
// touches lock-free atomics and async-signal-safe calls (signal, raise).
#pragma once
#include <atomic>

namespace animat::stop {

inline constexpr long long kRepeatWindowNs = 1'000'000'000;  // 1 s

// While a StopScope lives (nesting allowed, any thread), SIGINT and SIGTERM set the flag; the
// previous dispositions are restored when the last one ends.
void enter();  // what StopScope's constructor does (for owners that cannot hold a scope)
void leave();  // ... and its destructor
class StopScope {
 public:
  StopScope() { enter(); }
  ~StopScope() { leave(); }
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;
};

// The flag the run loops poll (relaxed loads are enough: it only ever goes false -> true).
const std::atomic<bool>& flag();
bool requested();
// The first signal received (SIGINT or SIGTERM), 0 if none.
int signal_number();
// 128 + signal_number(), or 0 if no signal was received.
int exit_code();
// Sets the flag as SIGINT would (tests, or a component that saw the stop first).
void request(int signal_number);

}  // namespace animat::stop
