#include "render/pacing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace animat::render {

namespace {

constexpr double kMinSpeed = 0.01;  // never a standing video clock

int words(const std::string& text) {
  std::istringstream in(text);
  int n = 0;
  for (std::string w; in >> w;) ++n;
  return std::max(1, n);
}

}  // namespace

std::vector<std::string> parse_pacing_kinds(const std::string& text, const std::string& where) {
  std::vector<std::string> out;
  std::string known;
  for (const char* k : kPacingKinds) known += std::string(known.empty() ? "" : ", ") + k;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (std::none_of(std::begin(kPacingKinds), std::end(kPacingKinds), [&](const char* k) { return item == k; }))
      throw InputError(where, "unknown event kind '" + item + "' (expected a comma list of: " + known + ")");
    out.push_back(item);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

EventLog::EventLog(std::vector<std::string> kinds) {
  for (const std::string& k : kinds) {
    select_ = select_ || k == "select";
    reload_ = reload_ || k == "reload";
    reflex_ = reflex_ || k == "reflex";
    node_ = node_ || k == "node";
    resource_ = resource_ || k == "resource";
  }
}

void EventLog::observe(const sim::Simulation& sim) {
  const sim::SimState& s = sim.state();
  bool hit = (select_ && s.dorsal_act >= 0 && s.dorsal_act != last_act_) || (reflex_ && s.reflex && !last_reflex_);
  for (const sim::SimEvent& e : s.events)
    hit = hit || (reload_ && (e.kind == EventKind::ReloadStart || e.kind == EventKind::ReloadStop)) ||
          (node_ && e.kind == EventKind::NodeCreated) || (resource_ && e.kind == EventKind::ResourceReached);
  last_act_ = s.dorsal_act;
  last_reflex_ = s.reflex;
  if (hit) times_.push_back(s.t_s);
}

Pacing::Pacing(const PacingOptions& o, std::vector<double> event_times, std::vector<world::Caption> captions)
    : o_(o), events_(std::move(event_times)) {
  std::sort(events_.begin(), events_.end());
  if (!(o_.s_per_word > 0)) return;
  // A caption is on screen from its start until it ends or a later-starting one replaces it.
  std::stable_sort(captions.begin(), captions.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  for (std::size_t i = 0; i < captions.size(); ++i) {
    const world::Caption& c = captions[i];
    double end = c.t_s + c.duration_s;
    if (i + 1 < captions.size()) end = std::min(end, std::max(c.t_s, captions[i + 1].t_s));
    if (end > c.t_s) captions_.push_back({c.t_s, end, (end - c.t_s) / (words(c.text) * o_.s_per_word)});
  }
}

double Pacing::operator()(double t) const {
  double v = o_.speed;
  if (o_.slowmo_speed > 0) {
    const auto it = std::lower_bound(events_.begin(), events_.end(), t - o_.window_s);
    if (it != events_.end() && *it <= t + o_.window_s) v = std::min(v, o_.slowmo_speed);
  }
  for (const Span& c : captions_)
    if (c.t0 <= t && t < c.t1) v = std::min(v, c.max_speed);
  return std::max(kMinSpeed, v);
}

}  // namespace animat::render
