#include "core/json_error.hpp"

#include <cctype>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"

namespace animat {

namespace {

std::string line_col(const std::string& text, const std::string& file, std::size_t byte) {
  long line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') line++, col = 1;
    else ++col;
  }
  return location(file, line, col);
}

// The first occurrence of `token` standing alone as a JSON number.
std::size_t find_number(const std::string& text, const std::string& token) {
  auto delimiter = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}'; };
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) {
    const std::size_t end = at + token.size();
    if ((at == 0 || delimiter(text[at - 1])) && (end == text.size() || delimiter(text[end]))) return at;
  }
  return text.size();
}

}  // namespace

void throw_json_error(const std::string& text, const std::string& file, const std::exception& e, const std::string& invalid) {
  if (const auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
    std::string what = pe->what();
    auto pos = what.find("column ");
    if (pos != std::string::npos) pos = what.find(": ", pos);
    what = pos == std::string::npos ? what : what.substr(pos + 2);
    throw InputError(line_col(text, file, pe->byte > 0 ? pe->byte - 1 : 0), invalid + ": " + escaped(what));
  }
  if (const auto* oe = dynamic_cast<const nlohmann::json::out_of_range*>(&e); oe && oe->id == 406) {
    const std::string what = oe->what();
    const auto a = what.find('\''), b = what.rfind('\'');
    const std::string token = a != std::string::npos && b > a ? what.substr(a + 1, b - a - 1) : std::string();
    throw InputError(line_col(text, file, find_number(text, token)),
                     "number out of range for a double: " + token + " (expected a finite number)");
  }
  throw;
}

}  // namespace animat
