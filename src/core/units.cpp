#include "core/units.hpp"

#include <charconv>
#include <cmath>

#include "core/errors.hpp"

namespace animat {

double parse_duration_s(const std::string& text, const std::string& option) {
  const auto bad = [&]() {
    return InputError(option, "expected a duration such as 4h, 30min, 90s or 250ms, got '" + text + "'");
  };
  double v = 0;
  const char* b = text.data();
  const char* e = text.data() + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p == b) throw bad();
  const std::string unit(p, e);
  double scale = 0;
  if (unit.empty() || unit == "s") scale = 1;
  else if (unit == "ms") scale = 1e-3;
  else if (unit == "min" || unit == "m") scale = 60;
  else if (unit == "h") scale = 3600;
  else throw bad();
  const double s = v * scale;
  if (!std::isfinite(s) || s < 0) throw bad();
  return s;
}

}  // namespace animat
