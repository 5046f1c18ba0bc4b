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

namespace {
std::string escape(std::string_view s, bool all) {
  std::string out;
  out.reserve(s.size());
  for (const unsigned char c : s) {
    if (!all && c >= 0x20 && c != 0x7f) {
      out += static_cast<char>(c);
    } else if (c == '\\' || c == '\'') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}
}  // namespace

std::string escaped(std::string_view s) { return escape(s, true); }
std::string one_line(std::string_view s) { return escape(s, false); }

std::string in_quotes(std::string_view s) {
  std::string out(1, '\'');  // appended: GCC 12's -Wrestrict misfires on "'" + std::string
  out.append(escaped(s)).append(1, '\'');
  return out;
}

}  // namespace animat
