// What an experiment's output folder keeps so that no finished run is lost (issue 13):
//
//   shard.json  the plan manifest, written before the first map or run: experiment, runs,
//               runs_scale, scenes, seed_index, shard, shards, total_runs and `plan`, a
//               fingerprint of everything the runs depend on (plan_fingerprint), and
//               `binary`, the build's (binary_fingerprint).
//   runs.csv    one row per finished run (rows_csv format), appended with one write(2) as
//               soon as the run ends, in completion order; rewritten sorted by run index with
//               the results. A run cut by a signal is not a result and is not written.
//   maps/       the pre-built maps (complete or absent: AtomicFile).
//
// Rerunning the same command into the folder resumes: the maps on disk are kept, the runs in
// runs.csv are not run again, and the results are those of an uninterrupted run (runs are
// deterministic from their seeds; only wall_s differs). A folder whose manifest names another
// plan is refused (InputError) rather than mixed.
#pragma once
#include <mutex>
#include <string>
#include <vector>

#include "sim/experiment.hpp"

namespace animat::sim {

// Hex FNV-1a 64 of the plan: name, seed index, the scene files' bytes, the mapping specs and
// every run's spec (index, row, replicate, scene, seed, condition, tick, phase, absent,
// overrides, map file name, stand rule, stop rule). Equal fingerprints give equal runs with
// the same build.
std::string plan_fingerprint(const ExperimentPlan& plan);

// Hex FNV-1a 64 of this executable's bytes (/proc/self/exe; "" if unreadable). The runs also
// depend on the model's defaults, which live in the code: a folder begun by another build is
// refused on resume (the manifest's `binary`), so that two models are never mixed in one table.
std::string binary_fingerprint();

// The runs.csv of one output folder, appended as runs finish. Thread-safe.
class RunLog {
 public:
  // Opens (or creates, with the header) `path`, reads the rows already there and checks each
  // against `plan` (InputError "file:line: ..." for a row of another plan). A torn last line
  // (a process killed during its write) is cut off.
  RunLog(const std::string& path, const ExperimentPlan& plan);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  const std::vector<RunRow>& rows() const { return rows_; }  // as read at opening
  void append(const RunRow& r);  // one write(2): in the file when it returns

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mu_;
  std::vector<RunRow> rows_;
};

}  // namespace animat::sim
