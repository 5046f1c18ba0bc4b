// The picture side of a live session (issue 7), shared by `animat view` and
// `animat run --script` so that both draw the same frames: the frame builder that observes
// every tick, the render options with the layers the session switched, and a recording
// through render::Capture (the same code as --video) started and stopped by the session.
#pragma once
#include <memory>
#include <string>

#include "render/capture.hpp"
#include "render/draw_list.hpp"
#include "render/sim_frame.hpp"
#include "sim/session.hpp"

namespace animat::render {

class LiveFrames {
 public:
  // `record` gives the recordings' options (fps, speed, codec, size, and the context: gl, or
  // current_context for the window); its video_path is set by record_start.
  LiveFrames(const sim::Simulation& sim, const RenderOptions& o, const CaptureOptions& record);
  ~LiveFrames();

  // After every completed tick: the builder, and the recording if one runs.
  void on_tick();
  // The frame of the current state, with the scene's caption in effect; `speed_factor` is
  // what the overlay shows (the session's real-time factor).
  FrameState frame(double speed_factor) const;
  const RenderOptions& options() const { return opt_; }
  // Switches one layer by its --layers name (InputError(where) if unknown).
  void set_layer(const std::string& name, bool on, const std::string& where = "layer");

  void record_start(const std::string& path);  // InputError if one is running or the path is bad
  void record_stop();                          // finishes the video (no-op if none runs)
  bool recording() const { return capture_ != nullptr; }
  const std::string& recording_path() const { return recording_path_; }

  // Session hooks for every picture action but the screenshot (the driver's own).
  void install(sim::SessionHooks& h);

 private:
  const sim::Simulation& sim_;
  RenderOptions opt_;
  CaptureOptions record_;
  SimFrameBuilder builder_;
  std::unique_ptr<Capture> capture_;
  std::string recording_path_;
};

// What a click at pixel `p` of a frame hits (-1: nothing): the resource whose square holds
// it, the dorsal channel whose bars are nearest in x inside the dorsal panel, the ventral
// channel whose direction holds it in the polar panel.
int resource_at(const FrameState& f, const DrawList& d, P2 p);
int dorsal_channel_at(const DrawList& d, P2 p);
int ventral_channel_at(const DrawList& d, P2 p);

}  // namespace animat::render
