#include "sim/run_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::sim {

namespace fs = std::filesystem;

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::string_view s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // field separator
  }
  void add(double v) {
    std::string t;
    append_double(t, v);
    add(t);
  }
  void add(const std::optional<double>& v) { v ? add(*v) : add("-"); }
  void add_int(long long v) { add(std::to_string(v)); }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_all(int fd, const std::string& s, const std::string& path) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

}  // namespace

std::string plan_fingerprint(const ExperimentPlan& plan) {
  Fnv f;
  f.add(plan.name);
  f.add_int(plan.seed_index);
  for (const auto& p : plan.scene_paths) f.add(file_bytes(p));
  for (const auto& m : plan.mappings) {
    f.add_int(m.scene);
    f.add(std::to_string(m.seed));
    f.add(m.duration_s);
    f.add(fs::path(m.map_path).filename().string());
  }
  for (const auto& r : plan.runs) {
    const SimParams& p = r.params;
    f.add_int(r.index), f.add_int(r.row), f.add_int(r.replicate), f.add_int(r.scene), f.add(r.row_label);
    f.add(std::to_string(p.run.seed));
    f.add_int(p.run.condition == Condition::A ? 0 : 1);
    f.add(p.run.tick_s), f.add(p.run.bg_dt_s);
    f.add_int(p.run.phase == world::Phase::Mapping ? 0 : 1);
    for (const auto& a : p.run.absent) f.add(a);
    for (const world::OverrideField& o : world::kOverrideFields) f.add(p.run.overrides.*o.value);  // E, Ep, fear, w_plan, w_taxon_ep
    f.add(p.run.map_in.empty() ? std::string() : fs::path(p.run.map_in).filename().string());
    f.add_int(static_cast<int>(p.model.stand));
    f.add(r.rule.max_duration_s);
    f.add_int(r.rule.stop_on_reload_ep), f.add_int(r.rule.stop_needs_usable);
  }
  return f.hex();
}

std::string binary_fingerprint() {
  static const std::string h = [] {
    const std::string bytes = file_bytes("/proc/self/exe");
    if (bytes.empty()) return std::string();
    Fnv f;
    f.add(bytes);
    return f.hex();
  }();
  return h;
}

RunLog::RunLog(const std::string& path, const ExperimentPlan& plan) : path_(path) {
  std::string text = file_bytes(path);
  const std::string header = rows_csv({});
  const size_t last_nl = text.rfind('\n');
  if (text.size() < header.size() || last_nl == std::string::npos) {
    text = header;  // absent, empty or a torn header: start afresh
  } else if (last_nl + 1 != text.size()) {
    text.resize(last_nl + 1);  // a torn last row: that run is run again
  }
  rows_ = parse_rows_csv(text, path);
  for (size_t i = 0; i < rows_.size(); ++i) {
    const RunRow& r = rows_[i];
    const bool known = r.index >= 0 && r.index < static_cast<int>(plan.runs.size());
    const RunSpec* s = known ? &plan.runs[r.index] : nullptr;
    if (!s || s->row != r.row || s->replicate != r.replicate || s->params.run.seed != r.seed)
      throw InputError(location(path, static_cast<long>(i) + 2),
                       "run " + std::to_string(r.index) + " is not a run of this plan (another experiment's runs.csv?)");
  }
  // Rewritten whole (through a temporary) so that a torn tail is gone before we append.
  AtomicFile fresh(path);
  fresh.write(text);
  fresh.commit();
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw InputError(path, std::string("cannot open for appending: ") + std::strerror(errno));
}

RunLog::~RunLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RunLog::append(const RunRow& r) {
  const std::string csv = rows_csv({r});
  const std::string line = csv.substr(csv.find('\n') + 1);
  std::lock_guard<std::mutex> lock(mu_);
  write_all(fd_, line, path_);
}

}  // namespace animat::sim
