#include "app/capture_cli.hpp"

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

}  // namespace animat::app
