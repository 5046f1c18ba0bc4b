#include "render/capture.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"
#include "render/draw_list.hpp"
#include "render/frame_json.hpp"
#include "render/gl_renderer.hpp"
#include "render/image.hpp"

namespace animat::render {

namespace {

// Signals: while a Capture lives, SIGINT and SIGTERM set core/stop.hpp's flag (polled through
// Capture::interrupted()) so the video and frames are finalised instead of lost.

constexpr double kTimeEps = 1e-9;

std::string frame_name(long frame, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06ld.%s", frame, ext);
  return buf;
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void write_still(const FrameState& s, const RenderOptions& o, GlBackend gl, const std::string& path) {
  AtomicFile out(path);  // an unwritable path fails before any rendering
  const auto ctx = GlContext::create(gl);
  GlRenderer r(o.width_px, o.height_px, ctx->get_proc(), o.font_path);
  out.write(encode_png(r.render(s, o)));
  out.commit();
}

StillRenderer::StillRenderer(GlBackend gl, int width_px, int height_px, const std::string& font_path)
    : ctx_(GlContext::create(gl)), renderer_(std::make_unique<GlRenderer>(width_px, height_px, ctx_->get_proc(), font_path)) {}

StillRenderer::~StillRenderer() {
  ctx_->make_current();
  renderer_.reset();  // GL objects go before the context
}

void StillRenderer::write(const FrameState& s, const RenderOptions& o, const std::string& path) {
  AtomicFile out(path);  // an unwritable path fails before any rendering
  ctx_->make_current();  // another context (a capture's) may be current
  out.write(encode_png(renderer_->render(s, o)));
  out.commit();
}

void parse_size(const std::string& text, const std::string& where, int& width, int& height) {
  const size_t x = text.find('x');
  auto num = [&](const std::string& s, int& out) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(s);
    return true;
  };
  int w = 0, h = 0;
  if (x == std::string::npos || !num(text.substr(0, x), w) || !num(text.substr(x + 1), h))
    throw InputError(where, "expected WIDTHxHEIGHT in pixels like 1280x720, got '" + text + "'");
  if (w < 16 || w > 7680 || h < 16 || h > 4320 || w % 2 || h % 2)
    throw InputError(where, "expected even sizes with 16 <= width <= 7680 and 16 <= height <= 4320, got '" + text + "'");
  width = w;
  height = h;
}

void validate(const CaptureOptions& o) {
  if (!(o.fps > 0) || !(o.fps <= 240)) throw InputError("--fps", "expected a frame rate with 0 < fps <= 240");
  if (!(o.speed > 0) || !std::isfinite(o.speed))
    throw InputError("--speed", "expected a positive number of simulated seconds per video second");
  if (o.width_px < 16 || o.height_px < 16 || o.width_px > 7680 || o.height_px > 4320 || o.width_px % 2 || o.height_px % 2)
    throw InputError("--size", "expected even sizes with 16 <= width <= 7680 and 16 <= height <= 4320");
  if (!(o.from_s >= 0) || !std::isfinite(o.from_s)) throw InputError("--from", "expected a time >= 0 in seconds");
  if (!(o.to_s >= o.from_s)) throw InputError("--to", "expected a time not before --from");
  if (o.frames_every_steps < 0) throw InputError("--every", "expected an integer >= 1");
  if (o.video_path.empty() && o.frames_dir.empty()) throw std::invalid_argument("Capture: neither a video nor a frames directory");
}

Capture::Capture(const CaptureOptions& o) : opt_(o) {
  validate(opt_);
  opt_.render.width_px = opt_.width_px;
  opt_.render.height_px = opt_.height_px;
  // Outputs first (cheap, and their errors are the user's), then GL.
  if (!opt_.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt_.frames_dir, ec);
    if (ec || !std::filesystem::is_directory(opt_.frames_dir))
      throw InputError(opt_.frames_dir, "cannot create the frames directory: " + (ec ? ec.message() : std::string("not a directory")));
    frames_csv_ = std::make_unique<AtomicFile>((std::filesystem::path(opt_.frames_dir) / "frames.csv").string());
    frames_csv_->write("frame,t_s,step,png,json\n");
  }
  if (!opt_.video_path.empty()) {
    VideoOptions vo;
    vo.path = opt_.video_path;
    vo.width = opt_.width_px;
    vo.height = opt_.height_px;
    vo.fps = opt_.fps;
    vo.codec = opt_.codec;
    video_ = std::make_unique<VideoEncoder>(vo);
  }
  if (opt_.current_context) {
    renderer_ = std::make_unique<GlRenderer>(opt_.width_px, opt_.height_px, opt_.current_context, opt_.render.font_path);
  } else {
    ctx_ = GlContext::create(opt_.gl);
    renderer_ = std::make_unique<GlRenderer>(opt_.width_px, opt_.height_px, ctx_->get_proc(), opt_.render.font_path);
  }
  next_video_s_ = std::max(opt_.clock_origin_s, opt_.from_s);
  stop::enter();
  worker_ = std::thread([this] { work(); });
}

Capture::~Capture() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    if (!finished_) queue_.clear();
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  stop::leave();
  if (ctx_) ctx_->make_current();
  renderer_.reset();  // GL objects go before the context
  ctx_.reset();
}

bool Capture::interrupted() { return stop::requested(); }

const std::string& Capture::codec_name() const {
  static const std::string none;
  return video_ ? video_->codec_name() : none;
}

double Capture::video_speed(double t_s) const {
  const double v = opt_.pacing ? opt_.pacing(t_s) : opt_.speed;
  return std::isfinite(v) && v > 0 ? v : opt_.speed;
}

long Capture::video_due(double t_s) const {
  if (!video_) return 0;
  long n = 0;
  for (double next = next_video_s_; next <= t_s + kTimeEps && next <= opt_.to_s + kTimeEps; next += video_speed(next) / opt_.fps) ++n;
  return n;
}

double Capture::advance_video_clock(double t_s) {
  double speed = video_speed(next_video_s_);
  while (next_video_s_ <= t_s + kTimeEps && next_video_s_ <= opt_.to_s + kTimeEps) {
    speed = video_speed(next_video_s_);
    next_video_s_ += speed / opt_.fps;
  }
  return speed;
}

bool Capture::png_due(double t_s, long step) const {
  if (!frames_csv_) return false;
  if (t_s < opt_.from_s - kTimeEps || t_s > opt_.to_s + kTimeEps) return false;
  if (opt_.frames_every_steps > 0) return step % opt_.frames_every_steps == 0;
  return t_s + kTimeEps >= opt_.from_s + png_clock_ * opt_.speed / opt_.fps;
}

bool Capture::wants(double t_s, long step) const { return video_due(t_s) > 0 || png_due(t_s, step); }

void Capture::add(const FrameState& s, double t_s, long step) {
  if (finished_) throw std::logic_error("Capture::add after finish");
  rethrow_worker_error();
  const long repeats = video_due(t_s);
  const bool png = png_due(t_s, step);
  if (repeats == 0 && !png) return;
  if (png && opt_.frames_every_steps == 0) {
    // Advance the PNG clock past t (one PNG per due tick even if several clock ticks passed).
    while (t_s + kTimeEps >= opt_.from_s + png_clock_ * opt_.speed / opt_.fps) ++png_clock_;
  }
  Job job;
  {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return queue_.size() < kInFlight || worker_error_; });
    if (!free_buffers_.empty()) {
      job.rgba = std::move(free_buffers_.back());
      free_buffers_.pop_back();
    }
  }
  rethrow_worker_error();
  job.rgba.resize(static_cast<size_t>(opt_.width_px) * opt_.height_px * 4);
  if (ctx_) ctx_->make_current();  // another context (a still renderer's) may be current
  // The overlay shows the speed in effect: the pacing's for a video frame; PNG frames every K
  // steps without a video are stills, not frames of a clock, and say so.
  const double speed = repeats > 0 ? advance_video_clock(t_s) : opt_.speed;
  std::optional<FrameState> patched;
  if (!video_ && opt_.frames_every_steps > 0) {
    patched = s;
    patched->overlay.speed_factor = 0;
  } else if (opt_.pacing && repeats > 0) {
    patched = s;
    patched->overlay.speed_factor = speed;
  }
  const FrameState& f = patched ? *patched : s;
  renderer_->draw(build_draw_list(f, opt_.render), f);
  renderer_->read_rgba(job.rgba.data());
  job.video_repeats = static_cast<int>(repeats);
  job.png = png;
  job.t_s = t_s;
  job.step = step;
  if (png) {
    job.frame = png_count_++;
    job.json = frame_json(f, job.frame, t_s, step);
  }
  video_queued_ += repeats;
  {
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back(std::move(job));
  }
  cv_.notify_all();
  progress(t_s, false);
}

void Capture::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stop_ and nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    cv_.notify_all();
    try {
      for (int i = 0; i < job.video_repeats; ++i) video_->add_frame(job.rgba.data());
      if (job.png) {
        const std::filesystem::path dir(opt_.frames_dir);
        Image img;
        img.width = opt_.width_px;
        img.height = opt_.height_px;
        img.rgba = std::move(job.rgba);
        write_png(img, (dir / frame_name(job.frame, "png")).string(), 2);
        job.rgba = std::move(img.rgba);
        AtomicFile j((dir / frame_name(job.frame, "json")).string());
        j.write(job.json);
        j.commit();
        std::string row = std::to_string(job.frame) + ",";
        append_double(row, frame_time(job.t_s));  // 60.05, not 60.050000000000004
        // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on chained operator+ here.
        for (const std::string& field : {std::to_string(job.step), frame_name(job.frame, "png"), frame_name(job.frame, "json")}) {
          row += ',';
          row += field;
        }
        row += '\n';
        frames_csv_->write(row);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      worker_error_ = std::current_exception();
      queue_.clear();
      cv_.notify_all();
      return;
    }
    std::lock_guard<std::mutex> lock(mu_);
    free_buffers_.push_back(std::move(job.rgba));
  }
}

void Capture::rethrow_worker_error() {
  std::exception_ptr e;
  {
    std::lock_guard<std::mutex> lock(mu_);
    e = worker_error_;
  }
  if (e) std::rethrow_exception(e);
}

void Capture::finish() {
  if (finished_) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  rethrow_worker_error();
  finished_ = true;
  if (video_) video_->finish();
  if (frames_csv_) frames_csv_->commit();
  progress(0, true);
}

void Capture::progress(double t_s, bool final) {
  if (!(opt_.progress_end_s > 0) || !isatty(STDERR_FILENO)) return;
  if (final) {
    if (last_progress_wall_ >= 0) std::fputc('\n', stderr);
    return;
  }
  const double now = wall_s();
  if (last_progress_wall_ >= 0 && now - last_progress_wall_ < 0.2) return;
  last_progress_wall_ = now;
  const double f = std::clamp(t_s / opt_.progress_end_s, 0.0, 1.0);
  char bar[41];
  const int n = static_cast<int>(f * 40);
  for (int i = 0; i < 40; ++i) bar[i] = i < n ? '#' : '.';
  bar[40] = 0;
  std::fprintf(stderr, "\rcapture [%s] %3.0f%%  t = %.3f s  %ld video frames  %ld PNG", bar, f * 100, t_s, video_queued_, png_count_);
  std::fflush(stderr);
}

}  // namespace animat::render
