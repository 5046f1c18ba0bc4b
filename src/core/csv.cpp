#include "core/csv.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <cerrno>
#include <filesystem>

#include "core/errors.hpp"

namespace animat {

std::vector<std::string_view> split_csv_line(std::string_view line) {
  std::vector<std::string_view> out;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      break;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::optional<double> parse_finite(std::string_view field) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
  if (field.empty()) return std::nullopt;
  if (field.front() == '+') field.remove_prefix(1);
  double v = 0;
  auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

void append_double(std::string& out, double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, ptr);
}

void check_output_file(const std::string& path, const std::string& where) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (path.empty()) throw InputError(where, "expected a file name, got an empty one");
  if (fs::is_directory(p, ec)) throw InputError(where, in_quotes(path) + " is a folder, expected a file name");
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) throw InputError(where, "the folder " + in_quotes(dir.string()) + " of " + in_quotes(path) + " does not exist");
}

void check_output_file(const std::string& path, const std::string& where, std::initializer_list<std::string_view> extensions,
                       std::string_view kind) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string names;
  for (std::string_view e : extensions) {
    if (ext == e) return check_output_file(path, where);
    names += (names.empty() ? "" : ", ") + std::string(e);
  }
  throw InputError(where, in_quotes(path) + ": expected a name ending in " + names + " (" + std::string(kind) + ")");
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  f_ = std::fopen(partial_.c_str(), "wb");
  if (!f_) throw InputError(path_, std::string("cannot create output file: ") + std::strerror(errno));
  // Unbuffered: each write() reaches the file whole, so a process killed between writes
  // leaves a .partial that ends where a write ended (callers write whole rows, in chunks).
  std::setvbuf(f_, nullptr, _IONBF, 0);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::write(std::string_view s) {
  if (f_ && !s.empty()) std::fwrite(s.data(), 1, s.size(), f_);
}

void AtomicFile::commit() {
  if (!f_) return;
  bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
  ok = (std::fclose(f_) == 0) && ok;
  f_ = nullptr;
  if (!ok || std::rename(partial_.c_str(), path_.c_str()) != 0) {
    std::remove(partial_.c_str());
    throw InputError(path_, std::string("cannot write output file: ") + std::strerror(errno));
  }
}

void AtomicFile::discard() {
  if (f_) {
    std::fclose(f_);
    f_ = nullptr;
    std::remove(partial_.c_str());
  }
}

}  // namespace animat
