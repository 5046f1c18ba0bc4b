#include "bg/schedule.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::bg {

namespace {

// "d12" -> ('d', 12); anything else -> ('\0', -1).
std::pair<char, int> column_id(std::string_view name) {
  if (name.size() < 2 || (name[0] != 'd' && name[0] != 'v')) return {'\0', -1};
  int k = -1;
  auto [p, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), k);
  if (ec != std::errc() || p != name.data() + name.size() || k < 0) return {'\0', -1};
  if (name.size() > 2 && name[1] == '0') return {'\0', -1};  // no leading zeros: d01
  return {name[0], k};
}

}  // namespace

size_t Schedule::row_at(double t, size_t from) const {
  size_t r = from;
  while (r + 1 < t_s.size() && t_s[r + 1] <= t + 1e-9) ++r;
  return r;
}

Schedule parse_schedule(const std::string& text, const std::string& file) {
  Schedule s;
  s.file = file;
  std::istringstream in(text);
  std::string line;
  long lineno = 0;
  std::vector<std::string> names;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
    auto fields = split_csv_line(line);
    if (!have_header) {
      have_header = true;
      if (fields[0] != "t")
        throw InputError(location(file, lineno, 1), "bad header: first column must be 't', got '" +
                                                        std::string(fields[0]) + "'");
      for (size_t c = 1; c < fields.size(); ++c) {
        auto [kind, k] = column_id(fields[c]);
        const long col = static_cast<long>(c + 1);
        const std::string got(fields[c]);
        if (kind == '\0')
          throw InputError(location(file, lineno, col),
                           "bad header: expected a column 'dK' or 'vK', got '" + got + "'");
        if (kind == 'd') {
          if (s.ventral_channels > 0)
            throw InputError(location(file, lineno, col),
                             "bad header: dorsal column '" + got + "' after ventral columns");
          if (k != s.dorsal_channels)
            throw InputError(location(file, lineno, col), "bad header: expected 'd" +
                                                              std::to_string(s.dorsal_channels) +
                                                              "', got '" + got + "'");
          ++s.dorsal_channels;
        } else {
          if (k != s.ventral_channels)
            throw InputError(location(file, lineno, col), "bad header: expected 'v" +
                                                              std::to_string(s.ventral_channels) +
                                                              "', got '" + got + "'");
          ++s.ventral_channels;
        }
      }
      names.assign(fields.begin(), fields.end());
      if (names.size() < 2)
        throw InputError(location(file, lineno), "bad header: no salience columns (expected t,d0,...,v0,...)");
      continue;
    }
    if (fields.size() != names.size())
      throw InputError(location(file, lineno, static_cast<long>(std::min(fields.size(), names.size()) + 1)),
                       "expected " + std::to_string(names.size()) + " fields, got " +
                           std::to_string(fields.size()));
    Eigen::ArrayXd d(s.dorsal_channels), v(s.ventral_channels);
    double t = 0;
    for (size_t c = 0; c < fields.size(); ++c) {
      auto val = parse_finite(fields[c]);
      if (!val)
        throw InputError(location(file, lineno, static_cast<long>(c + 1)),
                         "column '" + names[c] + "': expected a finite number, got '" +
                             std::string(fields[c]) + "'");
      if (c == 0) t = *val;
      else if (c <= static_cast<size_t>(s.dorsal_channels)) d[c - 1] = *val;
      else v[c - 1 - s.dorsal_channels] = *val;
    }
    if (t < 0)
      throw InputError(location(file, lineno, 1), "t must be >= 0, got " + std::string(fields[0]));
    if (s.t_s.empty() && t != 0)
      throw InputError(location(file, lineno, 1), "the first row must have t = 0, got " + std::string(fields[0]));
    if (!s.t_s.empty() && t <= s.t_s.back())
      throw InputError(location(file, lineno, 1), "rows must be sorted by strictly increasing t: " +
                                                      std::string(fields[0]) + " after previous row's t");
    s.t_s.push_back(t);
    s.dorsal.push_back(std::move(d));
    s.ventral.push_back(std::move(v));
  }
  if (!have_header) throw InputError(location(file, 1), "empty file: expected header t,d0,...,v0,...");
  if (s.t_s.empty()) throw InputError(location(file, lineno + 1), "no data rows after the header");
  return s;
}

Schedule load_schedule(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "cannot open salience file: no such regular file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open salience file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_schedule(ss.str(), path);
}

}  // namespace animat::bg
