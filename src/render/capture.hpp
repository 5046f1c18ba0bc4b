// Capture: the reusable recorder that `animat bg` (and later `animat run` / `animat view`)
// feeds with one FrameState per finished tick (issue 6, "Capture").
//
//   Capture cap(options);                    // validates, opens GL, the video, the frames dir
//   for each tick: if (cap.wants(t, step)) cap.add(state_at_tick, t, step);
//                  if (cap.interrupted()) break;   // Ctrl-C / SIGTERM
//   cap.finish();                            // drains, finalises the MP4, commits frames.csv
//
// Timing: the video covers [from_s, to_s]; its first frame shows from_s (or clock_origin_s),
// and each next one the previous time + speed / fps, where speed (simulated seconds per video
// second) is `speed` or, with a pacing, pacing(t) (slow motion around events, reading time for
// captions). A frame is taken from the first tick at or after its time, and repeated if one
// tick spans several frames. PNG frames are taken at the constant `speed` clock by default, or
// every K ticks (`frames_every_steps`), inside [from_s, to_s]. The overlay shows the speed in
// effect.
//
// Threads: rendering and read-back run on the calling thread (it owns the GL context); a worker
// thread converts, encodes and writes (video frames, PNG, JSON), so encoding overlaps with
// rendering the next frame. At most `kInFlight` frames wait in the queue (back-pressure keeps
// memory bounded: the video is streamed, never held).
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_state.hpp"
#include "render/gl_context.hpp"
#include "render/video.hpp"

namespace animat {
class AtomicFile;
}

namespace animat::render {

class GlRenderer;

struct CaptureOptions {
  std::string video_path;  // "" : no video
  double fps = 30;
  double speed = 10;  // simulated seconds per video second (issue 6 default for `animat run`)
  int width_px = 1280, height_px = 720;
  std::string codec = "auto";
  std::string frames_dir;  // "" : no PNG frames
  double from_s = 0, to_s = std::numeric_limits<double>::infinity();
  long frames_every_steps = 0;  // 0: PNG frames at the video clock; K >= 1: every K ticks
  GlBackend gl = GlBackend::OSMesa;
  RenderOptions render;     // layers, font (size is taken from width_px/height_px)
  double progress_end_s = 0;  // > 0 and stderr a terminal: a progress bar up to this time
  // Recording started mid-run (the live window, scripts): the video starts at clock_origin_s.
  double clock_origin_s = 0;
  // Non-empty: the video's speed at simulated time t (render/pacing.hpp), instead of `speed`.
  std::function<double(double)> pacing;
  // Non-null: render on the context current on the calling thread (the live window's, loaded
  // through this function) instead of creating an offscreen one; `gl` is then unused.
  GetProcFn current_context = nullptr;
};

// Several stills from one offscreen context and renderer (`animat run --script` screenshots).
class StillRenderer {
 public:
  StillRenderer(GlBackend gl, int width_px, int height_px, const std::string& font_path);
  ~StillRenderer();
  // Renders `s` with `o` (its size must be the renderer's) and writes a PNG through AtomicFile.
  void write(const FrameState& s, const RenderOptions& o, const std::string& path);

 private:
  std::unique_ptr<GlContext> ctx_;
  std::unique_ptr<GlRenderer> renderer_;
};

// One still frame to a PNG (through AtomicFile): a context, a renderer, one render.
// `o.width_px`/`o.height_px` give the size.
void write_still(const FrameState& s, const RenderOptions& o, GlBackend gl, const std::string& path);

// Parses "WxH" (16 <= W <= 7680, 16 <= H <= 4320, both even: YUV 4:2:0). InputError(where).
void parse_size(const std::string& text, const std::string& where, int& width, int& height);
// Checks every option (InputError naming the option); called by the Capture constructor.
void validate(const CaptureOptions& o);

class Capture {
 public:
  static constexpr int kInFlight = 3;

  explicit Capture(const CaptureOptions& o);
  ~Capture();  // without finish(): the partial video and frames.csv are removed
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;

  // Does the tick ending at t_s (tick number `step`, 0 = the initial state) need a frame?
  bool wants(double t_s, long step) const;
  // Renders `s` for that tick and queues what it is due for (no-op if nothing is due).
  void add(const FrameState& s, double t_s, long step);
  // Waits for the worker, finalises the video and frames.csv. Rethrows a worker failure.
  void finish();

  // True once SIGINT or SIGTERM arrived (core/stop.hpp; a Capture holds a stop scope for its
  // lifetime, so the signal stops the loop instead of killing the process).
  static bool interrupted();

  long video_frames() const { return video_queued_; }
  long png_frames() const { return png_count_; }
  const std::string& codec_name() const;
  const CaptureOptions& options() const { return opt_; }
  const GlContext& context() const { return *ctx_; }  // not with current_context

 private:
  struct Job {
    std::vector<std::uint8_t> rgba;
    int video_repeats = 0;
    bool png = false;
    long frame = 0, step = 0;
    double t_s = 0;
    std::string json;
  };
  CaptureOptions opt_;
  std::unique_ptr<GlContext> ctx_;
  std::unique_ptr<GlRenderer> renderer_;
  std::unique_ptr<VideoEncoder> video_;
  std::unique_ptr<AtomicFile> frames_csv_;
  long video_queued_ = 0, png_count_ = 0, png_clock_ = 0;
  double next_video_s_ = 0;  // simulated time of the next video frame
  bool finished_ = false;
  double last_progress_wall_ = -1;

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  std::vector<std::vector<std::uint8_t>> free_buffers_;
  bool stop_ = false;
  std::exception_ptr worker_error_;
  std::thread worker_;

  bool png_due(double t_s, long step) const;
  long video_due(double t_s) const;  // frames due by t (next_video_s_ unchanged)
  double video_speed(double t_s) const;
  double advance_video_clock(double t_s);  // past t; returns the speed of the last frame
  void work();
  void rethrow_worker_error();
  void progress(double t_s, bool final);
};

}  // namespace animat::render
