#include "app/interrupt.hpp"

#include <csignal>

namespace animat::app {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void animat_on_sigint(int) { g_interrupted.store(true); }
}  // namespace

const std::atomic<bool>& install_sigint() {
  std::signal(SIGINT, animat_on_sigint);
  return g_interrupted;
}

void restore_sigint() { std::signal(SIGINT, SIG_DFL); }

bool interrupted() { return g_interrupted.load(); }

void request_interrupt() { g_interrupted.store(true); }

}  // namespace animat::app
