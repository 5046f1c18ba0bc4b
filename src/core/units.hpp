// Units at the edges: durations on the command line ("4h", "30min", "90s", "0.1s", "250ms",
// or a plain number of seconds) become seconds.
#pragma once
#include <string>

namespace animat {

// Throws InputError(option, "expected a duration such as 4h, 30min, 90s or 250ms, got '...'")
// for anything else, and for a negative or non-finite value.
double parse_duration_s(const std::string& text, const std::string& option);

}  // namespace animat
