// Ctrl-C for long commands: SIGINT sets a flag that the run loops poll, so they stop cleanly
// and finalise their files. One flag for the whole program.
#pragma once
#include <atomic>

namespace animat::app {

// Installs the handler (idempotent) and returns the flag it sets.
const std::atomic<bool>& install_sigint();
void restore_sigint();
// Whether Ctrl-C was pressed since the program started.
bool interrupted();
// Sets the flag as Ctrl-C would (another component saw the signal first).
void request_interrupt();

}  // namespace animat::app
