#include "core/errors.hpp"

namespace animat {

InputError::InputError(const std::string& where, const std::string& what)
    : std::runtime_error(where.empty() ? what : where + ": " + what) {}

std::string location(const std::string& file, long line, long col) {
  // Built with append(): GCC 12's -Wrestrict misfires on `s += ":" + std::to_string(n)`.
  std::string s = file;
  if (line > 0) s.append(1, ':').append(std::to_string(line));
  if (col > 0) s.append(1, ':').append(std::to_string(col));
  return s;
}

}  // namespace animat
