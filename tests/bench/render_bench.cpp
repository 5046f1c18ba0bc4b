// Renderer and capture benchmarks at 1280x720 (issue 6: the capture pipeline, render +
// overlay + read-back + encode, must reach 40 fps on the 2-core machine; the goal is 60).
//
//   build/animat_bench --benchmark_filter=Render
//
// The scene is a busy one: 20 walls, 4 resources, the animat with camera and sonars, 2 x 2000
// trajectory points, a 200-node map with 400 links, both loops, the overlay with histories.
// BM_RenderCapturePipeline reports "fps": frames through the whole pipeline per wall second,
// finish() (draining the encoder) included.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/angles.hpp"
#include "render/capture.hpp"
#include "render/draw_list.hpp"
#include "render/gl_context.hpp"
#include "render/gl_renderer.hpp"
#include "render/video.hpp"

using namespace animat::render;
using animat::kPi;

namespace {

FrameState busy_scene(double t) {
  FrameState s;
  s.arena_max_m = {10, 10};
  for (int i = 0; i < 20; ++i) {
    const double a = i * kPi / 10;
    s.walls.push_back({{5 + 4 * std::cos(a), 5 + 4 * std::sin(a)}, {5 + 4 * std::cos(a + 0.25), 5 + 4 * std::sin(a + 0.25)}, 40.0 + i * 8});
  }
  s.resources = {{ResourceType::E, {2, 8}, 0.5, ResourceStatus::Present, ""},
                 {ResourceType::Ep, {8, 8}, 0.5, ResourceStatus::Present, "Ep1"},
                 {ResourceType::Ep, {8, 2}, 0.5, ResourceStatus::Exhausted, "Ep2"},
                 {ResourceType::DA, {2, 2}, 0.5, ResourceStatus::Present, ""}};
  AnimatPose& an = s.animat;
  an.present = true;
  an.position_m = {5 + 2 * std::cos(t * 0.1), 5 + 2 * std::sin(t * 0.1)};
  an.heading_rad = t * 0.1 + kPi / 2;
  for (int k = 0; k < 36; ++k) an.camera_gray.push_back(std::fmod(k * 7.0 + t, 255.0));
  for (int k = 0; k < 8; ++k) an.sonar.push_back({k * kPi / 4, 1.0 + 0.3 * k});
  for (int i = 0; i < 2000; ++i) {
    const double ti = t - (2000 - i) * 0.5;
    s.true_trajectory.push_back({ti, {5 + 3 * std::cos(ti * 0.01), 5 + 3 * std::sin(ti * 0.013)}});
    s.estimated_trajectory.push_back({ti, {5.1 + 3 * std::cos(ti * 0.01), 5 + 3 * std::sin(ti * 0.013)}});
  }
  for (int i = 0; i < 200; ++i)
    s.map.nodes.push_back({{1 + (i % 20) * 0.42, 1 + (i / 20) * 0.85}, std::fmod(i * 0.37 + t * 0.01, 1.0), {0.0, i % 7 == 0 ? 0.8 : 0.0, 0.0}});
  for (int i = 0; i < 200; ++i) {
    if (i % 20 != 19) s.map.links.push_back({i, i + 1});
    if (i + 20 < 200) s.map.links.push_back({i, i + 20});
  }
  s.map.planned_direction_rad = 1.0;
  s.dorsal.salience = {0.4, 0.7};
  s.dorsal.nucleus[kEpIndex] = {0.14, 0.0};
  s.dorsal.threshold = 0.045;
  s.dorsal.selected = 1;
  s.dorsal.channel_names = {"ReloadE", "ReloadEp"};
  for (int k = 0; k < 36; ++k) {
    const double d = std::min(std::abs(k - 9), 36 - std::abs(k - 9));
    s.ventral.salience.push_back(0.5 * std::exp(-0.1 * d * d));
    s.ventral.nucleus[kEpIndex].push_back(0.2 + 0.6 * (1 - std::exp(-0.05 * d * d)));
  }
  s.ventral.threshold = 0.26;
  s.ventral.heading_rad = kPi / 2;
  OverlayValues& o = s.overlay;
  o.t_s = t;
  o.E = 0.6;
  o.Ep = 0.3;
  o.D = 0.2;
  o.motivations = {{"m(E)", 0.3}, {"m(E_P)", 0.7}};
  o.selected_act = "ReloadEp";
  o.heading_rad = kPi / 2;
  o.speed_factor = 10;
  for (int i = 0; i < 300; ++i) {
    o.E_history.push_back(0.6f + 0.1f * std::sin(i * 0.05f));
    o.Ep_history.push_back(0.3f);
    o.D_history.push_back(i / 300.0f);
  }
  s.caption = "Benchmark scene";
  return s;
}

void BM_RenderDrawList(benchmark::State& st) {
  const FrameState s = busy_scene(1000);
  RenderOptions o;
  for (auto _ : st) benchmark::DoNotOptimize(build_draw_list(s, o));
}
BENCHMARK(BM_RenderDrawList)->Unit(benchmark::kMicrosecond);

void BM_RenderGlReadback(benchmark::State& st) {
  auto ctx = GlContext::create(GlBackend::OSMesa);
  GlRenderer r(1280, 720, ctx->get_proc(), RenderOptions{}.font_path);
  std::vector<std::uint8_t> px(1280 * 720 * 4);
  RenderOptions o;
  double t = 1000;
  for (auto _ : st) {
    const FrameState s = busy_scene(t += 1);
    r.draw(build_draw_list(s, o), s);
    r.read_rgba(px.data());
  }
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderGlReadback)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(100);

void BM_RenderEncodeOnly(benchmark::State& st) {
  const auto path = std::filesystem::temp_directory_path() / "animat_bench_encode.mp4";
  VideoOptions vo;
  vo.path = path.string();
  std::vector<std::uint8_t> px(1280 * 720 * 4);
  {
    auto ctx = GlContext::create(GlBackend::OSMesa);
    GlRenderer r(1280, 720, ctx->get_proc(), RenderOptions{}.font_path);
    const FrameState s = busy_scene(1000);
    r.draw(build_draw_list(s, RenderOptions{}), s);
    r.read_rgba(px.data());
  }
  VideoEncoder enc(vo);
  for (auto _ : st) enc.add_frame(px.data());
  enc.finish();
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RenderEncodeOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(150);

void BM_RenderCapturePipeline(benchmark::State& st) {
  const auto path = std::filesystem::temp_directory_path() / "animat_bench_capture.mp4";
  CaptureOptions o;
  o.video_path = path.string();
  o.fps = 30;
  o.speed = 30;  // one frame per simulated second: every add() is a frame
  long step = 0;
  double total_wall = 0, total_frames = 0;
  for (auto _ : st) {
    // One benchmark iteration = a 150-frame (5 s) video, wall time from the first add() to
    // the end of finish().
    Capture cap(o);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 150; ++i, ++step) {
      const double t = static_cast<double>(i);
      cap.add(busy_scene(1000 + t), t, step);
    }
    cap.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.SetIterationTime(wall);
    total_wall += wall;
    total_frames += static_cast<double>(cap.video_frames());
  }
  st.counters["fps"] = benchmark::Counter(total_frames / total_wall);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RenderCapturePipeline)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(2);

}  // namespace
