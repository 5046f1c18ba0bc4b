// The capture options checked and the pacing's first pass (app/capture_cli.hpp): in the render
// module (app/gfx.hpp), since they parse the render stack's sizes, layers and GL names.
#include <cmath>
#include <memory>

#include "app/capture_cli.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"
#include "render/caption_track.hpp"
#include "render/frame_state.hpp"
#include "render/pacing.hpp"

namespace animat::app {

render::CaptureOptions CaptureCli::options() const {
  render::CaptureOptions o;
  if (!video.empty()) check_video_file(video, "--video");
  o.video_path = video;
  o.frames_dir = frames;
  o.fps = fps;
  o.speed = speed;
  render::parse_size(size, "--size", o.width_px, o.height_px);
  o.codec = codec;
  if (codec != "auto" && codec != "libx264" && codec != "mpeg4")
    throw InputError("--codec", "unknown codec '" + codec + "' (expected auto, libx264 or mpeg4)");
  o.from_s = from;
  o.to_s = to;
  if (every_step) o.frames_every_steps = 1;
  if (every) {
    if (*every < 1) throw InputError(every_name, "expected an integer >= 1");
    o.frames_every_steps = *every;
  }
  o.gl = render::parse_gl_backend(gl, "--gl");
  o.render.layers = render::parse_layers(layers, "--layers");
  render::validate(o);
  return o;
}

void add_pacing(render::CaptureOptions& o, const CaptureCli& c, const world::Scene& scene, const sim::SimParams& params,
                double max_duration_s) {
  if (!(c.slowmo >= 0) || !std::isfinite(c.slowmo)) throw InputError("--slowmo", "expected a speed >= 0 (0: off)");
  if (!(c.slowmo_window >= 0) || !std::isfinite(c.slowmo_window)) throw InputError("--slowmo-window", "expected seconds >= 0");
  if (!(c.caption_s_per_word >= 0) || !(c.caption_s_per_word <= 10))
    throw InputError("--caption-s-per-word", "expected seconds per word in [0, 10]");
  render::PacingOptions po;
  po.speed = o.speed;
  po.slowmo_speed = c.slowmo;
  po.window_s = c.slowmo_window;
  po.kinds = render::parse_pacing_kinds(c.slowmo_on, "--slowmo-on");
  po.s_per_word = c.caption_s_per_word;
  const bool captions = !scene.captions.empty() && po.s_per_word > 0;
  if (o.video_path.empty() || (!(po.slowmo_speed > 0) && !captions)) return;
  // The first pass: the same run (deterministic from its seed), events and captions only.
  sim::Simulation sim(scene, params);
  render::EventLog events(po.kinds);
  render::CaptionTrack track(scene.captions);
  const double end = std::min(max_duration_s, o.to_s + po.window_s);
  while (sim.state().t_s < end - 1e-9 && !sim.state().dead && !stop::requested()) {
    sim.tick();
    events.observe(sim);
    track.observe(sim.state().events);
  }
  const auto pacing = std::make_shared<render::Pacing>(po, events.times(), track.resolved());
  o.pacing = [pacing](double t) { return (*pacing)(t); };
}

}  // namespace animat::app
