// The live window (see live_view.hpp). Sections: window and context, nucleus history, action
// log, frame pacing, the frame in the window, controls (ViewUi: mouse, keys and the column of
// panels), main loop (run_view: one frame = events, ticks, draw, blit, controls, swap).
#include "render/live_view.hpp"

#include "render/gl_api.hpp"  // before GLFW: GLFW_INCLUDE_NONE keeps GL/gl.h out
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <numbers>

#include "core/csv.hpp"
#include "core/stop.hpp"
#include "core/errors.hpp"
#include "render/draw_list.hpp"
#include "render/gl_renderer.hpp"
#include "render/image.hpp"
#include "render/imgui_gl.hpp"
#include "render/live.hpp"
#include "sim/session.hpp"

namespace animat::render {

namespace {

constexpr const char* kWhere = "animat view";
constexpr int kControlsW = 360;  // width of the controls column, window pixels
constexpr const char* kHeadless = "run headless instead: animat run SCENE --video FILE.mp4 (or --script FILE)";

// ---- window and context ---------------------------------------------------------------------
std::string g_glfw_error;
void on_glfw_error(int, const char* text) { g_glfw_error = text ? text : "?"; }
void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

struct Glfw {
  GLFWwindow* window = nullptr;
  Glfw(int w, int h, const std::string& title) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) throw InputError(kWhere, std::string("no display (DISPLAY is not set); ") + kHeadless);
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) throw InputError(kWhere, "no display (glfwInit failed: " + g_glfw_error + "); " + kHeadless);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
    if (!window) {
      glfwTerminate();
      throw InputError(kWhere, "cannot open an OpenGL 3.3 core window (" + g_glfw_error + "); " + kHeadless);
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    try {
      load_gl(glfw_proc);
    } catch (const std::exception& e) {
      glfwDestroyWindow(window);
      glfwTerminate();
      throw InputError(kWhere, e.what());
    }
  }
  ~Glfw() {
    glfwDestroyWindow(window);
#if !defined(__SANITIZE_ADDRESS__)
    // Under ASan GLFW is left to process exit (as EGL in gl_context.cpp): glfwTerminate
    // unloads libGL and Mesa's GLX driver, and LeakSanitizer can then no longer attribute (and
    // suppress) the driver's own process-lifetime allocations ("unknown module").
    glfwTerminate();
#endif
  }
};

// ---- nucleus history of every channel, one sample per tick -----------------------------------
struct NucleusHistory {
  static constexpr double kSeconds = 10;
  std::size_t keep = 200;
  std::deque<std::vector<float>> dorsal, ventral;  // per tick: nucleus * channels + channel
  void observe(const sim::SimState& s, double tick_s) {
    keep = static_cast<std::size_t>(std::lround(kSeconds / tick_s));
    auto pack = [](const bg::LoopState& l) {
      std::vector<float> v;
      for (int n = 0; n < bg::kNucleusCount; ++n)
        for (int k = 0; k < l.y[n].size(); ++k) v.push_back(static_cast<float>(l.y[n][k]));
      return v;
    };
    dorsal.push_back(pack(s.bg.dorsal));
    ventral.push_back(pack(s.bg.ventral));
    while (dorsal.size() > keep) dorsal.pop_front(), ventral.pop_front();
  }
  std::vector<float> series(bool is_dorsal, int channel, int nucleus, int channels) const {
    const auto& h = is_dorsal ? dorsal : ventral;
    std::vector<float> out;
    out.reserve(h.size());
    for (const auto& v : h) out.push_back(v[static_cast<std::size_t>(nucleus * channels + channel)]);
    return out;
  }
};

// ---- action log ------------------------------------------------------------------------
class ActionLog {
 public:
  explicit ActionLog(const std::string& path) : path_(path) {
    if (path.empty()) return;
    f_ = std::fopen(path.c_str(), "w");
    if (!f_) throw InputError(path, "--log-actions: cannot write the action log");
    put("# animat view --log-actions: every action of the session, replayable with --script\n");
  }
  ~ActionLog() {
    if (f_) std::fclose(f_);
  }
  ActionLog(const ActionLog&) = delete;
  ActionLog& operator=(const ActionLog&) = delete;
  bool open() const { return f_ != nullptr; }
  bool quit_logged() const { return quit_; }
  void add(const sim::ScriptAction& a, double t_s) {
    put(sim::format_action(a, t_s) + "\n");
    quit_ = quit_ || a.kind == sim::ActionKind::Quit;
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  bool quit_ = false;
  void put(const std::string& line) {
    if (std::fputs(line.c_str(), f_) < 0 || std::fflush(f_) != 0) throw InputError(path_, "--log-actions: write failed");
  }
};

sim::ScriptAction action(sim::ActionKind k) {
  sim::ScriptAction a;
  a.kind = k;
  return a;
}

sim::ScriptAction set_action(sim::LiveParam p, double v) {
  sim::ScriptAction a = action(sim::ActionKind::Set);
  a.param = p;
  a.value = v;
  return a;
}

sim::ScriptAction step_action(sim::StepUnit unit) {
  sim::ScriptAction a = action(sim::ActionKind::Step);
  a.unit = unit;
  return a;
}

// The controls: their own ImGui context, GLFW input, the same OpenGL3 backend.
struct Controls {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* ui = ImGui::CreateContext();
  bool gl_ok = false;
  explicit Controls(GLFWwindow* w) {
    ImGui::SetCurrentContext(ui);
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(w, true);
    gl_ok = imgui_gl_init(glfw_proc);
  }
  ~Controls() {
    ImGui::SetCurrentContext(ui);
    if (gl_ok) imgui_gl_shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(ui);
    ImGui::SetCurrentContext(previous);
  }
  Controls(const Controls&) = delete;
  Controls& operator=(const Controls&) = delete;
};

// ---- frame pacing: ticks for this frame --------------------------------------------------------
// The session's speed times the wall time since the last frame, at most 1/30 s of work per frame,
// and never a backlog caught up.
class Pacer {
 public:
  Pacer() : t_start_(std::chrono::steady_clock::now()), last_wall_(wall()) {}
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count(); }
  void advance(sim::Session& ses, double tick_s) {
    const double now = wall();
    const double dt = std::min(0.25, now - last_wall_);
    last_wall_ = now;
    if (!ses.running()) {
      budget_s_ = 0;
      return;
    }
    const bool flat_out = ses.jumping() || std::isinf(ses.speed());
    budget_s_ = flat_out ? std::numeric_limits<double>::infinity() : budget_s_ + dt * ses.speed();
    const double frame_end = now + 1.0 / 30.0;
    while (ses.running() && budget_s_ >= tick_s && !ses.ended() && wall() < frame_end) {
      ses.advance();
      budget_s_ -= tick_s;
      ses.fire_due();
    }
    if (flat_out || budget_s_ > 4 * tick_s) budget_s_ = 0;
  }

 private:
  std::chrono::steady_clock::time_point t_start_;
  double last_wall_, budget_s_ = 0;
};

// ---- the frame in the window ------------------------------------------------------------------
// Where the W x H frame sits in the window: it fills what the controls column leaves, at its
// aspect, centred.
struct WindowFit {
  int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;  // framebuffer and window sizes
  double fit = 1;                                // frame pixels -> framebuffer pixels
  int dx = 0, dy = 0, dw = 0, dh = 0;            // the frame's rectangle in the framebuffer (GL: y up)
  // A mouse position (window coordinates) in frame pixels.
  P2 to_frame(ImVec2 mouse) const {
    const double px_per_win = win_w > 0 ? static_cast<double>(fb_w) / win_w : 1.0;
    return {static_cast<float>((mouse.x * px_per_win - dx) / fit), static_cast<float>((mouse.y * px_per_win - (fb_h - dy - dh)) / fit)};
  }
};

WindowFit fit_frame(GLFWwindow* window, int W, int H) {
  WindowFit f;
  glfwGetFramebufferSize(window, &f.fb_w, &f.fb_h);
  glfwGetWindowSize(window, &f.win_w, &f.win_h);
  const int panel_fb = f.win_w > 0 ? kControlsW * f.fb_w / f.win_w : kControlsW;
  f.fit = std::min(static_cast<double>(std::max(1, f.fb_w - panel_fb)) / W, static_cast<double>(f.fb_h) / H);
  f.dw = static_cast<int>(W * f.fit), f.dh = static_cast<int>(H * f.fit);
  f.dx = panel_fb + (f.fb_w - panel_fb - f.dw) / 2, f.dy = (f.fb_h - f.dh) / 2;
  return f;
}

// The renderer's FBO onto the window.
void blit_frame(const GlRenderer& r, const WindowFit& f, int W, int H) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Viewport(0, 0, f.fb_w, f.fb_h);
  gl.ClearColor(0, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.framebuffer());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.BlitFramebuffer(0, 0, W, H, f.dx, f.dy, f.dx + f.dw, f.dy + f.dh, GL_COLOR_BUFFER_BIT, f.fit == 1.0 ? GL_NEAREST : GL_LINEAR);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

// The whole window as the user sees it (frame and controls), for docs and tests.
void save_window_png(const WindowFit& f, const std::string& path) {
  Image img;
  img.width = f.fb_w;
  img.height = f.fb_h;
  img.rgba.resize(static_cast<std::size_t>(f.fb_w) * f.fb_h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, f.fb_w, f.fb_h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  std::vector<std::uint8_t> flipped(img.rgba.size());
  const std::size_t stride = static_cast<std::size_t>(f.fb_w) * 4;
  for (int y = 0; y < f.fb_h; ++y) std::copy_n(img.rgba.data() + (f.fb_h - 1 - y) * stride, stride, flipped.data() + y * stride);
  img.rgba = std::move(flipped);
  write_png(img, path);
}

// ---- controls -----------------------------------------------------------------------------------
// What the controls keep between frames. Every change they make to the run is a script action
// applied by the session (user()), so that the action log replays it; its errors go to the
// status line.
class ViewUi {
 public:
  ViewUi(sim::Simulation& sim, LiveFrames& live) : sim_(sim), live_(live) {}
  void attach(sim::Session& ses) { ses_ = &ses; }
  void set_status(std::string s) { status_ = std::move(s); }
  void plot(bool dorsal, int channel) { plot_dorsal_ = dorsal, plot_channel_ = channel; }
  NucleusHistory& history() { return history_; }

  void mouse(const FrameState& f, const DrawList& d, P2 m, bool captured);
  void keys(bool captured);
  void window(float fps_shown, int win_h);

 private:
  sim::Simulation& sim_;
  LiveFrames& live_;
  sim::Session* ses_ = nullptr;
  NucleusHistory history_;
  bool plot_dorsal_ = false;
  int plot_channel_ = -1;
  std::string status_;  // last message of the controls (a saved still, an error)
  int dragging_ = -1;
  int placing_ = -1;  // resource type to add at the next click, -1: none
  float speed_ui_ = 1.0f;
  double jump_ui_ = 60;
  char still_name_[256] = "still.png", video_name_[256] = "recording.mp4";

  void user(const sim::ScriptAction& a) {
    try {
      ses_->apply(a);
    } catch (const std::exception& e) {
      status_ = e.what();
    }
  }
  void place_resource(const DrawList& d, P2 m);
  void run_buttons();
  void parameters();
  void layers();
  void resources();
  void record();
  void nuclei();
};

// Clicks on the frame: place a resource, pick one to drag, or pick a channel to plot.
void ViewUi::mouse(const FrameState& f, const DrawList& d, P2 m, bool captured) {
  if (!captured && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (placing_ >= 0 && d.layout.world.contains(m) && d.world_px.scale > 0) {
      place_resource(d, m);
    } else if (const int r = resource_at(f, d, m); r >= 0) {
      dragging_ = r;
    } else if (const int k = dorsal_channel_at(d, m); k >= 0) {
      plot(true, k);
    } else if (const int k2 = ventral_channel_at(d, m); k2 >= 0) {
      plot(false, k2);
    }
  }
  if (dragging_ < 0) return;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) || !(d.world_px.scale > 0)) {
    dragging_ = -1;
    return;
  }
  const Vec2 w = d.world_px.to_world(m);
  sim::ScriptAction a = action(sim::ActionKind::Move);
  a.text = sim_.world().resources()[static_cast<std::size_t>(dragging_)].spec.label;
  a.x_m = std::clamp(w.x, f.arena_min_m.x, f.arena_max_m.x);
  a.y_m = std::clamp(w.y, f.arena_min_m.y, f.arena_max_m.y);
  user(a);
}

void ViewUi::place_resource(const DrawList& d, P2 m) {
  sim::ScriptAction a = action(sim::ActionKind::Add);
  a.type = static_cast<animat::ResourceType>(placing_);
  const char* names[] = {"E", "Ep", "DA"};
  for (int n = 1;; ++n) {
    a.text = std::string(names[placing_]) + "_user" + std::to_string(n);
    if (sim_.world().resource_index(a.text) < 0) break;
  }
  const Vec2 w = d.world_px.to_world(m);
  a.x_m = w.x, a.y_m = w.y;
  user(a);
  placing_ = -1;
}

// Keys (when no text field has the keyboard): space run/pause, right arrow one world step,
// down arrow one BG step.
void ViewUi::keys(bool captured) {
  if (captured) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false))
    user(action(ses_->paused() ? sim::ActionKind::Resume : sim::ActionKind::Pause));
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) user(step_action(sim::StepUnit::Tick));
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) user(step_action(sim::StepUnit::Bg));
}

// The controls column, docked left of the frame.
void ViewUi::window(float fps_shown, int win_h) {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kControlsW), static_cast<float>(std::max(1, win_h))), ImGuiCond_Always);
  if (ImGui::Begin("controls", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse)) {
    const sim::SimState& s = sim_.state();
    const sim::Session& ses = *ses_;
    ImGui::Text("t = %.3f s  tick %ld  BG step %d/%d", s.t_s, s.tick, sim_.bg_step_in_tick(), sim_.bg_substeps());
    ImGui::Text("%s  %.0f fps%s", ses.paused() ? (ses.jumping() ? "paused (jumping)" : "paused") : "running", fps_shown,
                ses.script().actions.empty() ? "" : ses.script_done() ? "  script done" : "  script running");
    run_buttons();
    if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) parameters();
    if (ImGui::CollapsingHeader("Layers")) layers();
    if (ImGui::CollapsingHeader("Resources")) resources();
    if (ImGui::CollapsingHeader("Record")) record();
    if (plot_channel_ >= 0 && ImGui::CollapsingHeader("Nuclei", ImGuiTreeNodeFlags_DefaultOpen)) nuclei();
    if (plot_channel_ < 0) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      ImGui::TextWrapped("Click a dorsal bar or a ventral direction to plot its nuclei.");
      ImGui::PopStyleColor();
    }
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  }
  ImGui::End();
}

// Run / pause, steps, speed, jump.
void ViewUi::run_buttons() {
  const sim::Session& ses = *ses_;
  if (ImGui::Button(ses.paused() ? "Run" : "Pause")) user(action(ses.paused() ? sim::ActionKind::Resume : sim::ActionKind::Pause));
  ImGui::SameLine();
  if (ImGui::Button("Step world")) user(step_action(sim::StepUnit::Tick));
  ImGui::SameLine();
  if (ImGui::Button("Step BG")) user(step_action(sim::StepUnit::Bg));
  bool max_speed = std::isinf(ses.speed());
  if (!max_speed) speed_ui_ = static_cast<float>(ses.speed());
  if (ImGui::Checkbox("max", &max_speed)) {
    sim::ScriptAction a = action(sim::ActionKind::Speed);
    a.value = max_speed ? std::numeric_limits<double>::infinity() : speed_ui_;
    user(a);
  }
  // The value is printed beside the slider, not inside it where the handle covers it.
  ImGui::SameLine();
  ImGui::SetNextItemWidth(150);
  if (ImGui::SliderFloat("##speed", &speed_ui_, static_cast<float>(sim::kMinSpeed), static_cast<float>(sim::kMaxSpeed), "",
                         ImGuiSliderFlags_Logarithmic)) {
    sim::ScriptAction a = action(sim::ActionKind::Speed);
    a.value = std::clamp<double>(speed_ui_, sim::kMinSpeed, sim::kMaxSpeed);
    user(a);
  }
  ImGui::SameLine();
  if (max_speed) ImGui::TextUnformatted("speed max");
  else ImGui::Text("speed x%.1f", ses.speed());
  ImGui::InputDouble("##jump", &jump_ui_, 10, 60, "%.1f s");
  ImGui::SameLine();
  if (ImGui::Button("Jump to") && jump_ui_ > sim_.state().t_s) {
    sim::ScriptAction a = action(sim::ActionKind::Jump);
    a.value = jump_ui_;
    user(a);
  }
}

void ViewUi::parameters() {
  const sim::SimState& s = sim_.state();
  const auto& w = sim_.salience_weights();
  float v[6] = {static_cast<float>(w.ventral.plan), static_cast<float>(w.ventral.taxon_ep), static_cast<float>(s.internal.fear),
                static_cast<float>(s.internal.energy), static_cast<float>(s.internal.potential_energy),
                static_cast<float>(sim_.navigation().params().hebb_forget_rate_per_s)};
  const sim::LiveParam p[6] = {sim::LiveParam::WPlan, sim::LiveParam::WTaxon, sim::LiveParam::Fear,
                               sim::LiveParam::E,     sim::LiveParam::Ep,     sim::LiveParam::Gain};
  const char* label[6] = {"W_plan", "W_taxon", "Fear", "E", "E_P", "Hebbian gain"};
  const float hi[6] = {1.5f, 1.5f, 1.0f, 1.0f, 1.0f, 1.0f};
  for (int i = 0; i < 6; ++i)
    if (ImGui::SliderFloat(label[i], &v[i], 0.0f, hi[i], i == 5 ? "%.4f" : "%.3f")) user(set_action(p[i], v[i]));
}

void ViewUi::layers() {
  static const char* names[] = {"world", "animat", "camera", "sonar", "trajectories", "map", "dorsal", "ventral", "overlay", "caption",
                                "legend", "timeline"};
  for (int i = 0; i < 12; ++i) {
    bool on = (live_.options().layers >> i) & 1u;
    if (ImGui::Checkbox(names[i], &on)) {
      sim::ScriptAction a = action(sim::ActionKind::Layer);
      a.text = names[i];
      a.on = on;
      user(a);
    }
    if (i % 3 != 2) ImGui::SameLine();
  }
  ImGui::NewLine();
}

void ViewUi::resources() {
  ImGui::TextWrapped("Drag a square to move it. Add: pick a type, then click in the arena.");
  const auto& res = sim_.world().resources();
  for (std::size_t i = 0; i < res.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("%-10s %-9s (%.2f, %.2f)", res[i].spec.label.c_str(), world::resource_state_name(res[i].state), res[i].spec.centre.x,
                res[i].spec.centre.y);
    ImGui::SameLine();
    if (ImGui::SmallButton(res[i].removed ? "restore" : "remove")) {
      sim::ScriptAction a = action(res[i].removed ? sim::ActionKind::Restore : sim::ActionKind::Remove);
      a.text = res[i].spec.label;
      user(a);
    }
    ImGui::PopID();
  }
  const char* types[] = {"add E", "add E_P", "add DA"};
  for (int t = 0; t < 3; ++t) {
    if (t) ImGui::SameLine();
    if (ImGui::RadioButton(types[t], placing_ == t)) placing_ = placing_ == t ? -1 : t;
  }
}

void ViewUi::record() {
  ImGui::InputText("##still", still_name_, sizeof still_name_);
  ImGui::SameLine();
  if (ImGui::Button("Save still")) {
    sim::ScriptAction a = action(sim::ActionKind::Screenshot);
    a.text = still_name_;
    user(a);
  }
  ImGui::InputText("##video", video_name_, sizeof video_name_);
  ImGui::SameLine();
  if (ImGui::Button(live_.recording() ? "Stop recording" : "Record")) {
    sim::ScriptAction a = action(live_.recording() ? sim::ActionKind::RecordStop : sim::ActionKind::RecordStart);
    a.text = video_name_;
    user(a);
    if (a.kind == sim::ActionKind::RecordStop) status_ = std::string("wrote ") + video_name_;
  }
  if (live_.recording()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording %s", live_.recording_path().c_str());
}

void ViewUi::nuclei() {
  const int channels = plot_dorsal_ ? control::kDorsalChannels : control::kVentralChannels;
  ImGui::Text("%s channel %d, last %.0f s", plot_dorsal_ ? "dorsal" : "ventral", plot_channel_, NucleusHistory::kSeconds);
  for (int n = 0; n < bg::kNucleusCount; ++n) {
    const std::vector<float> y = history_.series(plot_dorsal_, plot_channel_, n, channels);
    ImGui::PlotLines(kNucleusNames[static_cast<std::size_t>(n)], y.data(), static_cast<int>(y.size()), 0, nullptr, 0.0f, 1.0f,
                     ImVec2(250, 26));
  }
}

// Frames per second as the controls show it, over half-second windows.
class FpsMeter {
 public:
  explicit FpsMeter(double now) : mark_(now) {}
  void frame(double now) {
    ++frames_, ++window_frames_;
    if (now - mark_ < 0.5) return;
    shown_ = static_cast<float>(window_frames_ / (now - mark_));
    mark_ = now;
    window_frames_ = 0;
  }
  float shown() const { return shown_; }
  long frames() const { return frames_; }

 private:
  double mark_;
  long frames_ = 0, window_frames_ = 0;
  float shown_ = 0;
};

}  // namespace

// ---- main loop ---------------------------------------------------------------------------------
sim::RunSummary run_view(sim::Simulation& sim, sim::Script script, const sim::StopRule& rule, const ViewOptions& o) {
  const int W = o.render.width_px, H = o.render.height_px;
  // The controls are docked in a column of their own left of the frame (as the Box2D samples
  // app does): nothing covers the picture.
  Glfw glfw(W + kControlsW, H, o.title.empty() ? std::string("animat view") : o.title);
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) throw InputError(kWhere, "the window's OpenGL is older than 3.3 core");

  auto frame_renderer = std::make_unique<GlRenderer>(W, H, glfw_proc, o.render.font_path);
  CaptureOptions rec = o.record;
  rec.width_px = W;
  rec.height_px = H;
  rec.current_context = glfw_proc;
  LiveFrames live(sim, o.render, rec);
  Controls controls(glfw.window);
  if (!controls.gl_ok) throw InputError(kWhere, "Dear ImGui's OpenGL3 backend failed on the window");

  ViewUi ui(sim, live);
  std::unique_ptr<sim::Session> session;
  sim::SessionHooks hooks;
  live.install(hooks);
  auto on_tick_live = hooks.on_tick;
  hooks.on_tick = [&] {
    on_tick_live();
    ui.history().observe(sim.state(), sim.params().run.tick_s);
  };
  hooks.screenshot = [&](const std::string& path) {
    const FrameState f = live.frame(session->speed());
    write_png(frame_renderer->render(f, live.options()), path);
    ui.set_status("saved " + path);
    std::printf("animat view: screenshot %s at t = %g s\n", path.c_str(), sim.state().t_s);
  };
  hooks.plot = [&](bool dorsal, int channel) { ui.plot(dorsal, channel); };
  // The action log is written and flushed line by line, so that a killed window (SIGKILL,
  // a crash) still leaves every action applied until then.
  ActionLog log(o.log_actions);
  if (log.open()) hooks.applied = [&](const sim::ScriptAction& a, double t_s) { log.add(a, t_s); };
  session = std::make_unique<sim::Session>(sim, std::move(script), hooks, rule);
  sim::Session& ses = *session;
  ui.attach(ses);

  Pacer pacer;
  FpsMeter fps(pacer.wall());
  // SIGTERM and SIGINT close the window as the user would (core/stop.hpp): the log gets its
  // quit line, a recording is finished, and main exits with 128 + the signal.
  const stop::StopScope stop_scope;
  while (!glfwWindowShouldClose(glfw.window) && !ses.ended() && !stop::requested()) {
    glfwPollEvents();
    ses.fire_due();
    pacer.advance(ses, sim.params().run.tick_s);
    // The frame, into the renderer's FBO, then onto the window.
    const FrameState f = live.frame(ses.speed());
    const DrawList d = build_draw_list(f, live.options());
    frame_renderer->draw(d, f);
    const WindowFit fit = fit_frame(glfw.window, W, H);
    blit_frame(*frame_renderer, fit, W, H);
    // Controls.
    ImGui::SetCurrentContext(controls.ui);
    imgui_gl_new_frame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    ui.mouse(f, d, fit.to_frame(io.MousePos), io.WantCaptureMouse);
    ui.keys(io.WantCaptureKeyboard);
    ui.window(fps.shown(), fit.win_h);
    ImGui::Render();
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    imgui_gl_render(ImGui::GetDrawData());
    if (ses.ended() && !o.window_png.empty()) save_window_png(fit, o.window_png);
    glfwSwapBuffers(glfw.window);
    fps.frame(pacer.wall());
  }
  const double wall_s = pacer.wall();
  if (!ses.ended()) ses.end(sim::EndCause::Quit);  // the window was closed
  if (log.open() && !log.quit_logged()) log.add(action(sim::ActionKind::Quit), sim.state().t_s);
  live.record_stop();
  if (o.print_fps)
    std::printf("animat view: %ld frames in %.2f s: %.1f fps (%dx%d)\n", fps.frames(), wall_s, wall_s > 0 ? fps.frames() / wall_s : 0.0, W, H);
  return ses.summary(wall_s);
}

}  // namespace animat::render
