// Errors at the boundary (files, command line). See STYLE.md "Errors in three tiers":
// programming bugs are asserts; bad input is an InputError carrying where it happened, so the
// command prints one line "file:line:col: what was expected" and exits with code 2.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

namespace animat {

// Exit code for any bad input (file, key, command-line value).
inline constexpr int kExitBadInput = 2;

class InputError : public std::runtime_error {
 public:
  // `where` is "file", "file:line", "file:line:col" or "file: key.path"; `what` says what was
  // expected. The message is "where: what".
  InputError(const std::string& where, const std::string& what);
};

// The simulation's state became NaN or infinite (STYLE.md's third tier): the run stops with
// EndCause::NonFinite and this message. Not an InputError, so a run loop catches it alone and
// bad input still reaches main's one-line report.
class NonFiniteState : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line:col" helper.
std::string location(const std::string& file, long line = 0, long col = 0);

// Text from the outside (a key, a file name, an option value) made safe to print on one line:
// backslash, quote and every control or non-ASCII byte escaped (\n, \t, \xNN), so an error
// never spans two lines or drives the terminal. in_quotes() adds single quotes around it.
std::string escaped(std::string_view s);
std::string in_quotes(std::string_view s);
// Only the control bytes escaped (quotes and UTF-8 kept): how main.cpp prints every message,
// so that no error, whatever text it quotes, spans two lines or drives the terminal.
std::string one_line(std::string_view s);

}  // namespace animat
