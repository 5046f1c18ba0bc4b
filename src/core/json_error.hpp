// One line for every way nlohmann::json can refuse a file: a syntax error (parse_error, with
// its byte offset) and a number too large for a double (out_of_range 406, e.g. 1e400, which
// carries no position: the offending token is found in the text), as "file:line:col: ...".
#pragma once
#include <exception>
#include <string>

namespace animat {

// Throws InputError(file:line:col, "invalid JSON: ..." / "number out of range for a double: ...")
// for a parse_error or out_of_range thrown by nlohmann::json::parse on `text`; rethrows
// anything else unchanged.
// `invalid` names the syntax error ("invalid JSON", "not a valid JSON map file").
[[noreturn]] void throw_json_error(const std::string& text, const std::string& file, const std::exception& e,
                                   const std::string& invalid = "invalid JSON");

}  // namespace animat
