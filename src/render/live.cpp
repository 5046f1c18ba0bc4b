// LiveFrames (see live.hpp).
#include "render/live.hpp"

#include "core/errors.hpp"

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

}  // namespace animat::render
