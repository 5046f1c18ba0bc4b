#include "app/capture_cli.hpp"

#include "core/errors.hpp"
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
  sub->add_option("--from", c.from, "first simulated time of PNG frames (s)");
  sub->add_option("--to", c.to, "last simulated time of PNG frames (s)");
  auto* step = sub->add_flag("--every-step", c.every_step, "a PNG frame at every step");
  sub->add_option(every_name, c.every, "a PNG frame every K steps (default: at the video clock)")->excludes(step);
  sub->add_option("--gl", c.gl, "offscreen OpenGL: osmesa | egl")->capture_default_str();
  sub->add_option("--layers", c.layers, "layers drawn: all, none, or a list like world,animat or -sonar,-map")->capture_default_str();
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

}  // namespace animat::app
