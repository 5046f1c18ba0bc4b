// Small CSV helpers shared by every tool that reads or writes tables:
// strict number parsing, shortest round-trip formatting, and an output file that only
// appears under its final name once it is complete (no half-written output on error).
#pragma once
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace animat {

// Splits one CSV line on commas (no quoting: our tables hold numbers and plain names).
std::vector<std::string_view> split_csv_line(std::string_view line);

// Parses a whole field as a finite double; nullopt if empty, trailing junk, nan or inf.
std::optional<double> parse_finite(std::string_view field);

// Appends the shortest decimal text that reads back to exactly `v` (std::to_chars).
void append_double(std::string& out, double v);

// Checks, before any work, that a file can be created at `path`: its folder exists and `path`
// is not a folder. InputError(where, ...) otherwise (where: the option or the script line).
void check_output_file(const std::string& path, const std::string& where);
// ...and that its name ends in one of `extensions` (".png"; compared case-insensitively), which
// say what the file will hold (`kind`, e.g. "a PNG image"): a PNG written as shot.jpg misleads.
void check_output_file(const std::string& path, const std::string& where, std::initializer_list<std::string_view> extensions,
                       std::string_view kind);
// The two kinds the outputs hold: PNG stills and videos (the containers render::VideoEncoder
// writes H.264 or MPEG-4 part 2 into).
inline void check_png_file(const std::string& path, const std::string& where) {
  check_output_file(path, where, {".png"}, "a PNG image");
}
inline void check_video_file(const std::string& path, const std::string& where) {
  check_output_file(path, where, {".mp4", ".mkv", ".mov"}, "an MP4, Matroska or QuickTime video");
}

// Writes to "<path>.partial" and renames to `path` on commit(); if destroyed without
// commit() (error, exception) the partial file is removed. Writes are unbuffered (one write
// call each): buffer small pieces yourself. A killed process leaves the .partial file ending
// at the end of a write, or inside the last one (Linux stops a write at a page boundary on
// SIGKILL). sim/runner.cpp writes whole rows about every second.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws InputError if it cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(std::string_view s);
  void commit();  // flush, close, rename; throws InputError on failure
  void discard();
  const std::string& path() const { return path_; }

 private:
  std::string path_, partial_;
  std::FILE* f_ = nullptr;
};

}  // namespace animat
