// Salience schedules for `animat bg`: a CSV with header t,d0..d{N-1},v0..v{M-1}; each row's
// saliences hold from its t until the next row's t. Strict: every problem is an InputError
// "file:line:col: ..." (line and column 1-based; column counts fields).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace animat::bg {

struct Schedule {
  std::string file;
  int dorsal_channels = 0;
  int ventral_channels = 0;
  std::vector<double> t_s;              // row start times, sorted, first is 0
  std::vector<Eigen::ArrayXd> dorsal;   // per row, size dorsal_channels
  std::vector<Eigen::ArrayXd> ventral;  // per row, size ventral_channels
  // Row in effect at time t (the last row with t_s <= t, within 1e-9 s), walked forward from
  // row `from`, which must be in effect at or before t (callers step forward in time).
  size_t row_at(double t, size_t from = 0) const;
};

Schedule parse_schedule(const std::string& text, const std::string& file);
Schedule load_schedule(const std::string& path);  // throws InputError if unreadable

}  // namespace animat::bg
