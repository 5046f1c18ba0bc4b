// The captions of one run: the scene's fixed-time captions, and its event captions (`on`,
// world::Caption) placed at the run's own events as it goes. Event captions fire in list order:
// each at the first matching event at or after its t_s and at or after the previous event
// caption's start. At time t the caption shown is the one that started last among those in
// effect, as world::caption_at.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "world/scene.hpp"

namespace animat::render {

class CaptionTrack {
 public:
  CaptionTrack() = default;
  explicit CaptionTrack(std::vector<world::Caption> captions);
  // The events of one finished tick.
  void observe(const std::vector<sim::SimEvent>& events);
  std::string text_at(double t_s) const;
  // Every caption with its start in this run so far (event captions that fired only), `on`
  // cleared: the list world::caption_at would need.
  std::vector<world::Caption> resolved() const;
  bool empty() const { return captions_.empty(); }

 private:
  std::vector<world::Caption> captions_;
  // Per caption, its `on` parsed once (the scene loader checked it): the kind, and the detail
  // it needs (nullopt: any detail). Fixed-time captions leave both unset.
  std::vector<std::optional<EventKind>> on_kind_;
  std::vector<std::optional<std::string>> on_detail_;
  std::vector<std::optional<double>> start_;  // per caption: its start (fixed: t_s)
  std::size_t next_ = 0;                      // the next event caption waiting for its event
  double last_start_ = 0;
  void skip_fixed();
};

}  // namespace animat::render
