#include "render/caption_track.hpp"

namespace animat::render {

CaptionTrack::CaptionTrack(std::vector<world::Caption> captions)
    : captions_(std::move(captions)), on_kind_(captions_.size()), on_detail_(captions_.size()), start_(captions_.size()) {
  for (std::size_t i = 0; i < captions_.size(); ++i) {
    const std::string& on = captions_[i].on;
    if (on.empty()) {
      start_[i] = captions_[i].t_s;
      continue;
    }
    const std::size_t colon = on.find(':');
    on_kind_[i] = event_kind(std::string_view(on).substr(0, colon));
    if (colon != std::string::npos) on_detail_[i] = on.substr(colon + 1);
  }
  skip_fixed();
}

void CaptionTrack::skip_fixed() {
  while (next_ < captions_.size() && captions_[next_].on.empty()) ++next_;
}

void CaptionTrack::observe(const std::vector<sim::SimEvent>& events) {
  for (const sim::SimEvent& e : events) {
    if (next_ >= captions_.size()) return;
    const world::Caption& c = captions_[next_];
    const bool detail_ok = !on_detail_[next_] || e.detail == *on_detail_[next_];
    if (on_kind_[next_] != e.kind || !detail_ok || e.t_s < c.t_s || e.t_s < last_start_) continue;
    start_[next_] = last_start_ = e.t_s;
    ++next_;
    skip_fixed();
  }
}

std::vector<world::Caption> CaptionTrack::resolved() const {
  std::vector<world::Caption> out;
  for (std::size_t i = 0; i < captions_.size(); ++i) {
    if (!start_[i]) continue;
    world::Caption c = captions_[i];
    c.t_s = *start_[i];
    c.on.clear();
    out.push_back(std::move(c));
  }
  return out;
}

std::string CaptionTrack::text_at(double t_s) const { return world::caption_at(resolved(), t_s); }

}  // namespace animat::render
