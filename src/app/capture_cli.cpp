#include "app/capture_cli.hpp"

#include <cmath>
#include <memory>

#include "core/errors.hpp"
#include "core/stop.hpp"
#include "render/caption_track.hpp"
#include "render/pacing.hpp"
#include "render/frame_state.hpp"

namespace animat::app {

void add_capture_options(CLI::App* sub, CaptureCli& c, const std::string& every_name, double default_speed) {
  c.speed = default_speed;
  c.every_name = every_name;
  sub->add_option("--video", c.video, "stream an H.264 MP4 of the run to FILE (MPEG-4 part 2 without libx264)");
  sub->add_option("--fps", c.fps, "video frame rate")->capture_default_str();
  sub->add_option("--speed", c.speed, "simulated seconds per video second")->capture_default_str();
  sub->add_option("--size", c.size, "frame size WIDTHxHEIGHT (even)")->capture_default_str();
  sub->add_option("--codec", c.codec, "auto | libx264 | mpeg4")->capture_default_str();
  sub->add_option("--frames", c.frames, "write numbered PNG frames, a JSON of every channel beside each, and frames.csv into DIR");
  sub->add_option("--from", c.from, "first simulated time of the video and the PNG frames (s)");
  sub->add_option("--to", c.to, "last simulated time of the video and the PNG frames (s)");
  auto* step = sub->add_flag("--every-step", c.every_step, "a PNG frame at every step");
  sub->add_option(every_name, c.every, "a PNG frame every K steps (default: at the video clock)")->excludes(step);
  sub->add_option("--gl", c.gl, "offscreen OpenGL: osmesa | egl")->capture_default_str();
  sub->add_option("--layers", c.layers, "layers drawn: all, none, or a list like world,animat or -sonar,-map")->capture_default_str();
}

void add_pacing_options(CLI::App* sub, CaptureCli& c) {
  sub->add_option("--slowmo", c.slowmo, "video speed (simulated s per video s) within --slowmo-window of an event; 0: off")
      ->capture_default_str();
  sub->add_option("--slowmo-on", c.slowmo_on, "events that slow the video: select, reload, reflex, node, resource")
      ->capture_default_str();
  sub->add_option("--slowmo-window", c.slowmo_window, "simulated seconds before and after an event")->capture_default_str();
  sub->add_option("--caption-s-per-word", c.caption_s_per_word, "minimum video seconds per caption word (0: off)")
      ->capture_default_str();
}

render::CaptureOptions CaptureCli::options() const {
  render::CaptureOptions o;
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
