// LiveFrames (see live.hpp).
#include "render/live.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "world/scene.hpp"

namespace animat::render {

LiveFrames::LiveFrames(const sim::Simulation& sim, const RenderOptions& o, const CaptureOptions& record)
    : sim_(sim), opt_(o), record_(record) {
}

LiveFrames::~LiveFrames() = default;  // an unfinished recording is removed (Capture)

void LiveFrames::on_tick() {
  builder_.observe(sim_);
  if (!capture_) return;
  const double t = sim_.state().t_s;
  const long step = sim_.state().tick;
  if (capture_->wants(t, step)) capture_->add(builder_.frame(sim_, record_.speed), t, step);
}


FrameState LiveFrames::frame(double speed_factor) const { return builder_.frame(sim_, speed_factor); }

void LiveFrames::set_layer(const std::string& name, bool on, const std::string& where) {
  const std::uint32_t bit = parse_layers(name, where);
  opt_.layers = on ? (opt_.layers | bit) : (opt_.layers & ~bit);
}

void LiveFrames::record_start(const std::string& path) {
  if (capture_) throw InputError(path, "a recording is already running (" + recording_path_ + "); stop it first");
  CaptureOptions co = record_;
  co.video_path = path;
  co.frames_dir.clear();
  co.render = opt_;
  co.clock_origin_s = sim_.state().t_s;
  co.progress_end_s = 0;
  capture_ = std::make_unique<Capture>(co);
  recording_path_ = path;
  const double t = sim_.state().t_s;
  capture_->add(builder_.frame(sim_, record_.speed), t, sim_.state().tick);  // the first frame: now
}

void LiveFrames::record_stop() {
  if (!capture_) return;
  capture_->finish();
  capture_.reset();
}

void LiveFrames::install(sim::SessionHooks& h) {
  h.on_tick = [this] { on_tick(); };
  h.record_start = [this](const std::string& p) { record_start(p); };
  h.record_stop = [this] { record_stop(); };
  h.layer = [this](const std::string& name, bool on) { set_layer(name, on); };
}

// ---- hit tests (the window's clicks) ----------------------------------------------------------
int resource_at(const FrameState& f, const DrawList& d, P2 p) {
  if (!(d.world_px.scale > 0)) return -1;
  for (int i = static_cast<int>(f.resources.size()) - 1; i >= 0; --i) {
    const Resource& r = f.resources[static_cast<std::size_t>(i)];
    const Vec2 w = d.world_px.to_world(p);
    if (std::abs(w.x - r.centre_m.x) <= r.size_m / 2 && std::abs(w.y - r.centre_m.y) <= r.size_m / 2) return i;
  }
  return -1;
}

int dorsal_channel_at(const DrawList& d, P2 p) {
  if (!d.layout.dorsal.contains(p)) return -1;
  int best = -1;
  float best_dx = std::numeric_limits<float>::infinity();
  for (const RectItem& r : d.rects) {
    if (r.tag != Tag::DorsalDrive && r.tag != Tag::DorsalEp) continue;
    const float dx = std::abs(p.x - (r.min.x + r.max.x) / 2);
    if (dx < best_dx) best_dx = dx, best = r.index;
  }
  return best;
}

int ventral_channel_at(const DrawList& d, P2 p) {
  if (!d.layout.ventral.contains(p)) return -1;
  for (const SectorItem& s : d.sectors) {
    if (s.tag != Tag::VentralEp) continue;
    const double r = std::hypot(p.x - s.centre.x, p.y - s.centre.y);
    if (r < 0.5 * s.r_inner_px) continue;  // the centre: no direction
    const double a = std::atan2(p.y - s.centre.y, p.x - s.centre.x);
    // Half a channel either side (the drawn sector covers 0.84 of it).
    const double mid = (s.a0_rad + s.a1_rad) / 2, half = (s.a1_rad - s.a0_rad) / 2 / 0.84;
    const double da = std::remainder(a - mid, 2 * std::numbers::pi);
    if (std::abs(da) <= half) return s.index;
  }
  return -1;
}

}  // namespace animat::render
