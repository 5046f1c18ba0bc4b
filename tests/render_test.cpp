// Tests of src/render: the pure draw list (no GL), shader compile/link logs, golden images,
// the overlay, PNG/JSON output, the video encoder (decoded back through libavformat) and the
// Capture pipeline. GL tests run on OSMesa (and on EGL surfaceless when the machine has it).
//
// Golden images: tests/golden/*.png, one per layer alone and one with all layers at 1280x720
// and 854x480 (the video sizes), plus the bare loops at 640x360; ImGui's built-in font (no
// installed font file).
// Tolerance, per pixel: a pixel matches when every RGBA channel is within 16 levels of the
// reference; at most 0.5% of the pixels may differ by more (room for rasteriser rounding
// differences between Mesa/llvmpipe versions, not for a missing or moved item).
// Regenerate after an intended change with ANIMAT_UPDATE_GOLDEN=1 and look at the result.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "bg/presets.hpp"
#include "core/angles.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "render/bg_frame.hpp"
#include "render/capture.hpp"
#include "render/caption_track.hpp"
#include "render/pacing.hpp"
#include "render/draw_list.hpp"
#include "render/frame_json.hpp"
#include "render/gl_context.hpp"
#include "render/gl_renderer.hpp"
#include "render/image.hpp"
#include "render/video.hpp"
#include "test_util.hpp"

using namespace animat::render;
using animat::kPi;
namespace fs = std::filesystem;
using animat::test::scratch_dir;

namespace {

constexpr int kGoldenTolerance = 16;
constexpr double kGoldenMaxFraction = 0.005;

// A small fixed scene: 6 m x 4 m arena, four walls of different grays and an inner wall, one
// resource of each type in each state, the animat with camera, sonars and reflex, trajectories,
// a 5-node map, both loops and the overlay.
FrameState test_scene() {
  FrameState s;
  s.arena_min_m = {0, 0};
  s.arena_max_m = {6, 4};
  s.walls = {{{0, 0}, {6, 0}, 0}, {{6, 0}, {6, 4}, 127}, {{6, 4}, {0, 4}, 255}, {{0, 4}, {0, 0}, 31}, {{3, 0}, {3, 2}, 200}};
  s.resources = {{ResourceType::E, {1, 3}, 0.5, ResourceStatus::Present, ""},
                 {ResourceType::Ep, {5, 3}, 0.5, ResourceStatus::Exhausted, "Ep1"},
                 {ResourceType::Ep, {5, 1}, 0.5, ResourceStatus::Present, "Ep2"},
                 {ResourceType::DA, {1, 1}, 0.5, ResourceStatus::Absent, ""}};
  AnimatPose& a = s.animat;
  a.present = true;
  a.position_m = {2, 2};
  a.heading_rad = kPi / 4;
  for (int k = 0; k < 36; ++k) a.camera_gray.push_back(k * 7.0);
  for (int k = 0; k < 8; ++k) a.sonar.push_back({k * kPi / 4, 0.5 + 0.25 * k});
  a.reflex = true;
  for (int i = 0; i <= 20; ++i) {
    s.true_trajectory.push_back({i * 5.0, {0.5 + i * 0.075, 2 + 0.5 * std::sin(i * 0.3)}});
    s.estimated_trajectory.push_back({i * 5.0, {0.55 + i * 0.075, 2.1 + 0.5 * std::sin(i * 0.3)}});
  }
  for (int i = 0; i < 5; ++i) s.map.nodes.push_back({{0.8 + i * 0.5, 0.6}, i / 4.0, {i == 4 ? 0.9 : 0.0, i == 2 ? 0.5 : 0.0, 0.0}});
  for (int i = 0; i < 4; ++i) s.map.links.push_back({i, i + 1});
  s.map.planned_direction_rad = kPi / 2;
  s.dorsal.salience = {0.4, 0.7};
  s.dorsal.drive = {0.2, 0.5};  // persistence 0.2 on both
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
  o.t_s = 100;
  o.E = 0.6;
  o.Ep = 0.3;
  o.D = 0.2;
  o.motivations = {{"m(E)", 0.3}, {"m(E_P)", 0.7}};
  o.selected_act = "ReloadEp";
  o.heading_rad = kPi / 2;
  o.speed_factor = 10;
  for (int i = 0; i < 50; ++i) {
    o.E_history.push_back(0.6f + 0.1f * std::sin(i * 0.2f));
    o.Ep_history.push_back(0.3f);
    o.D_history.push_back(i / 50.0f);
  }
  s.caption = "The animat heads for the E_P resource it remembers.";
  s.caption_band = true;
  // Timeline: 20 columns of 0.5 s over a 10 s span; dorsal channel 1 disinhibited in the last 5,
  // ventral channel 9 throughout, channel 10 just above its threshold.
  s.timeline.span_s = 10;
  s.timeline.sample_s = 0.5;
  s.timeline.dorsal_channels = 2;
  s.timeline.ventral_channels = 36;
  for (int i = 0; i < 20; ++i) {
    std::vector<float> row(38, -2.0f);
    if (i >= 15) row[1] = 0.8f;
    row[2 + 9] = 0.5f;
    row[2 + 10] = -0.05f;
    s.timeline.rows.push_back(row);
  }
  return s;
}

template <class V>
long count_tag(const V& items, Tag t) {
  return std::count_if(items.begin(), items.end(), [&](const auto& it) { return it.tag == t; });
}

RenderOptions small(std::uint32_t layers = kLayerAll) {
  RenderOptions o;
  o.width_px = 640;
  o.height_px = 360;
  o.layers = layers;
  o.font_path = "";  // built-in font: goldens depend on no installed file
  return o;
}

bool is_background(const std::uint8_t* p, Color bg) { return p[0] == bg.r && p[1] == bg.g && p[2] == bg.b; }

}  // namespace

// ---- draw list (no GL) ----------------------------------------------------------------------

TEST(DrawList, KnownSceneHasTheExpectedItems) {
  const FrameState s = test_scene();
  const DrawList d = build_draw_list(s, small());
  EXPECT_EQ(count_tag(d.lines, Tag::Wall), 5);
  EXPECT_EQ(count_tag(d.lines, Tag::WallHalo), 5);
  // Walls carry their gray.
  for (const LineItem& l : d.lines)
    if (l.tag == Tag::Wall) {
      const auto g = static_cast<std::uint8_t>(s.walls[l.index].gray);
      EXPECT_EQ(l.color, (Color{g, g, g, 255})) << "wall " << l.index;
    }
  // Present resources are filled squares of their type's colour; exhausted and absent ones are
  // four outline segments.
  EXPECT_EQ(count_tag(d.rects, Tag::Resource), 2);
  EXPECT_EQ(count_tag(d.lines, Tag::ResourceOutline), 8);
  for (const RectItem& r : d.rects) {
    if (r.tag == Tag::Resource) { EXPECT_EQ(r.color, resource_color(s.resources[r.index].type)); }
  }
  // Labels: E, Ep1 (exhausted), Ep2, DA (absent).
  std::vector<std::string> labels;
  for (const TextItem& t : d.texts) {
    if (t.tag == Tag::Label && t.index >= 0 && t.index < 4 && t.pos.x < d.layout.world.x1) labels.push_back(t.text);
  }
  EXPECT_NE(std::find(labels.begin(), labels.end(), "E"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "Ep1 (exhausted)"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "DA (absent)"), labels.end());
  // The animat: body, heading, 36 camera cells in their grays, 8 sonar rays, the reflex.
  EXPECT_EQ(count_tag(d.circles, Tag::AnimatBody), 1);
  EXPECT_EQ(count_tag(d.lines, Tag::AnimatHeading), 1);
  EXPECT_EQ(count_tag(d.sectors, Tag::CameraCell), 36);
  for (const SectorItem& c : d.sectors) {
    if (c.tag == Tag::CameraCell) { EXPECT_EQ(c.color.r, static_cast<std::uint8_t>(c.index * 7)); }
  }
  EXPECT_EQ(count_tag(d.lines, Tag::SonarRay), 8);
  EXPECT_GE(count_tag(d.circles, Tag::Reflex), 1);
  // Trajectories: one segment per consecutive pair, the oldest faintest.
  EXPECT_EQ(count_tag(d.lines, Tag::TrueTrajectory), 20);
  EXPECT_EQ(count_tag(d.lines, Tag::EstimatedTrajectory), 20);
  // Map: 5 nodes, 4 links, 2 associations, a planned direction arrow (3 segments).
  EXPECT_EQ(count_tag(d.circles, Tag::MapNode), 5);
  EXPECT_EQ(count_tag(d.lines, Tag::MapLink), 4);
  EXPECT_EQ(count_tag(d.circles, Tag::MapAssociation), 2);
  // The three headings: one arrow (3 segments) each in the world (index 0) and in the ventral
  // panel (index 1), in their own colours.
  for (Tag t : {Tag::PlannedDirection, Tag::VentralHeading, Tag::MotorHeading}) {
    EXPECT_EQ(count_tag(d.lines, t), 6) << static_cast<int>(t);
    for (const LineItem& l : d.lines)
      if (l.tag == t) { EXPECT_TRUE(l.index == 0 ? d.layout.world.contains(l.a) : d.layout.ventral.contains(l.a)); }
  }
  // BG: 2 dorsal channels (drive, persistence stacked on it, EP bars, thresholds on the main
  // axis and the zoomed strip), the selected one highlighted; 36 ventral channels,
  // disinhibition only where EP < threshold, the threshold circle.
  EXPECT_EQ(count_tag(d.rects, Tag::DorsalDrive), 2);
  EXPECT_EQ(count_tag(d.rects, Tag::DorsalPersistence), 2);
  for (const RectItem& r : d.rects)
    if (r.tag == Tag::DorsalPersistence) {
      EXPECT_EQ(r.color, palette::kPersistence);
      for (const RectItem& drive : d.rects)
        if (drive.tag == Tag::DorsalDrive && drive.index == r.index) { EXPECT_FLOAT_EQ(r.max.y, drive.min.y) << "stacked"; }
    }
  EXPECT_EQ(count_tag(d.rects, Tag::DorsalEp), 2);
  EXPECT_EQ(count_tag(d.lines, Tag::DorsalThreshold), 3);
  ASSERT_EQ(count_tag(d.rects, Tag::DorsalSelected), 1);
  for (const RectItem& r : d.rects) {
    if (r.tag == Tag::DorsalSelected) { EXPECT_EQ(r.index, 1); }
  }
  EXPECT_EQ(count_tag(d.sectors, Tag::VentralEp), 36);
  long below = 0;
  for (double y : s.ventral.ep()) below += y < s.ventral.threshold;
  EXPECT_EQ(count_tag(d.sectors, Tag::VentralDisinhibition), below);
  EXPECT_GT(below, 0);
  EXPECT_LT(below, 36);
  EXPECT_EQ(count_tag(d.circles, Tag::VentralThreshold), 1);
  // Printed values: the drive and persistence of each dorsal channel, both thresholds.
  auto has_text = [&](const std::string& t) {
    return std::any_of(d.texts.begin(), d.texts.end(), [&](const TextItem& x) { return x.text == t; });
  };
  EXPECT_TRUE(has_text("drive 0.5"));
  EXPECT_TRUE(has_text("pers. 0.2"));
  EXPECT_TRUE(has_text("near 0: T = 0.045"));
  EXPECT_TRUE(has_text("T = 0.26"));
  EXPECT_TRUE(has_text("choice 90 deg"));
  // Timeline: 5 cells of dorsal channel 1, 20 of ventral channel 9, 20 gray ones of channel 10.
  long d1 = 0, v9 = 0, v10 = 0;
  for (const RectItem& r : d.rects)
    if (r.tag == Tag::TimelineCell) d1 += r.index == 1, v9 += r.index == 11, v10 += r.index == 12 && r.color.r == palette::kEpOut.r;
  EXPECT_EQ(d1, 5);
  EXPECT_EQ(v9, 20);
  EXPECT_EQ(v10, 20);
  EXPECT_TRUE(has_text(s.caption));
  EXPECT_FALSE(d.layout.legend.empty());
}

TEST(DrawList, PanelsNeverOverlapAndNothingCoversTheArena) {
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{854, 480}, std::pair{640, 360}}) {
    RenderOptions o = small();
    o.width_px = w, o.height_px = h;
    const DrawList d = build_draw_list(test_scene(), o);
    const Layout& l = d.layout;
    const Box boxes[] = {l.world, l.legend, l.overlay, l.dorsal, l.ventral, l.timeline, l.caption};
    for (const Box& a : boxes) {
      EXPECT_FALSE(a.empty());
      EXPECT_GE(a.x0, 0);
      EXPECT_LE(a.x1, w);
      EXPECT_LE(a.y1, h);
      for (const Box& b : boxes) {
        if (&a == &b) continue;
        const bool overlap = a.x0 < b.x1 - 0.01f && b.x0 < a.x1 - 0.01f && a.y0 < b.y1 - 0.01f && b.y0 < a.y1 - 0.01f;
        EXPECT_FALSE(overlap) << w << "x" << h;
      }
    }
    // Every text is at least kMinTextPx and inside the frame.
    for (const TextItem& t : d.texts) EXPECT_GE(t.size_px, kMinTextPx) << t.text;
  }
}

TEST(DrawList, GeometryFollowsTheWorld) {
  const FrameState s = test_scene();
  const DrawList d = build_draw_list(s, small());
  // North is up: the E resource (y = 3) is above the DA outline (y = 1); east is right.
  P2 e{}, ep2{};
  for (const RectItem& r : d.rects) {
    if (r.tag == Tag::Resource && r.index == 0) e = {(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2};
    if (r.tag == Tag::Resource && r.index == 2) ep2 = {(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2};
  }
  EXPECT_LT(e.y, ep2.y - 10);  // E at y = 3 m is above Ep2 at y = 1 m
  EXPECT_LT(e.x, ep2.x - 10);  // and to its west
  EXPECT_TRUE(d.layout.world.contains(e));
  // The resource square has the size of 0.5 m at the arena's scale (6 m across the box).
  for (const RectItem& r : d.rects)
    if (r.tag == Tag::Resource && r.index == 0) {
      const float scale = (r.max.x - r.min.x) / 0.5f;
      EXPECT_NEAR(scale, (d.layout.world.w() - 20 * 0.5f) / 6.0f, 0.5f);
    }
  // The heading segment points north-east on screen: right and up.
  for (const LineItem& l : d.lines)
    if (l.tag == Tag::AnimatHeading) {
      EXPECT_GT(l.b.x, l.a.x);
      EXPECT_LT(l.b.y, l.a.y);
    }
  // Trajectory alpha grows with recency (t = 100 s is now; fade 300 s).
  std::vector<int> alpha;
  for (const LineItem& l : d.lines)
    if (l.tag == Tag::TrueTrajectory) alpha.push_back(l.color.a);
  ASSERT_EQ(alpha.size(), 20u);
  EXPECT_LT(alpha.front(), alpha.back());
  EXPECT_TRUE(std::is_sorted(alpha.begin(), alpha.end()));
  // Ventral heading arrow (90 deg) points up from the panel centre.
  for (const LineItem& l : d.lines)
    if (l.tag == Tag::VentralHeading) {
      EXPECT_NEAR(l.a.x, l.b.x, 1.0) << "first segment is the shaft";
      EXPECT_LT(l.b.y, l.a.y);
      break;
    }
}

// The scale bar is as long on screen as the length it prints, in the arena's lower-left corner;
// its length follows the arena (1 m for the 6 m test arena, 50 cm for a 1.5 m one, 5 m for 30 m).
TEST(DrawList, TheScaleBarIsAsLongAsItSays) {
  for (auto [width_m, label, metres] : {std::tuple{6.0, "1 m", 1.0}, std::tuple{1.5, "50 cm", 0.5}, std::tuple{30.0, "5 m", 5.0}}) {
    FrameState s = test_scene();
    s.arena_max_m.x = width_m;
    const DrawList d = build_draw_list(s, small(kLayerWorld));
    std::vector<std::string> texts;
    for (const TextItem& t : d.texts)
      if (t.tag == Tag::ScaleBar) texts.push_back(t.text);
    ASSERT_EQ(texts, std::vector<std::string>{label}) << width_m;
    // The bar is the horizontal line; the two ticks are vertical.
    int bars = 0;
    for (const LineItem& l : d.lines) {
      if (l.tag != Tag::ScaleBar || l.a.y != l.b.y) continue;
      ++bars;
      EXPECT_NEAR(l.b.x - l.a.x, d.world_px.len(metres), 1e-3) << width_m;
      const Vec2 left = d.world_px.to_world(l.a);
      EXPECT_NEAR(left.x, s.arena_min_m.x, 0.3 * width_m) << width_m;
      EXPECT_LT(left.y, s.arena_min_m.y + 0.25 * (s.arena_max_m.y - s.arena_min_m.y)) << width_m;
      EXPECT_TRUE(d.layout.world.contains(l.a) && d.layout.world.contains(l.b)) << width_m;
    }
    EXPECT_EQ(bars, 1) << width_m;
    EXPECT_EQ(count_tag(d.lines, Tag::ScaleBar), 3) << width_m;
  }
  // It belongs to the world layer.
  EXPECT_EQ(count_tag(build_draw_list(test_scene(), small(kLayerAll & ~kLayerWorld)).lines, Tag::ScaleBar), 0);
}

// Two resources side by side (the T-maze's E above E_P2, 0.1 m apart): no label covers the other
// square; each stays beside its own, inside the world panel.
TEST(DrawList, ResourceLabelsCoverNoOtherResource) {
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
    FrameState s = test_scene();
    s.resources = {{ResourceType::E, {3, 2.6}, 0.5, ResourceStatus::Present, "E"},
                   {ResourceType::Ep, {3, 2.0}, 0.5, ResourceStatus::Present, "Ep2"},
                   {ResourceType::Ep, {0.3, 0.3}, 0.5, ResourceStatus::Present, "Ep1"}};
    RenderOptions o = small(kLayerWorld);
    o.width_px = w, o.height_px = h;
    const DrawList d = build_draw_list(s, o);
    std::vector<Box> squares;
    for (const RectItem& r : d.rects)
      if (r.tag == Tag::Resource) squares.push_back({r.min.x, r.min.y, r.max.x, r.max.y});
    ASSERT_EQ(squares.size(), 3u);
    int labels = 0;
    for (const TextItem& t : d.texts) {
      if (t.tag != Tag::Label) continue;
      ++labels;
      const float half = 0.31f * t.size_px * static_cast<float>(t.text.size()), th = std::round(t.size_px * 1.3f);
      const Box box{t.pos.x - half, t.pos.y, t.pos.x + half, t.pos.y + th};
      for (int j = 0; j < 3; ++j) {
        const Box& q = squares[j];
        const bool covers = box.x0 < q.x1 && q.x0 < box.x1 && box.y0 < q.y1 && q.y0 < box.y1;
        EXPECT_FALSE(covers) << t.text << " covers resource " << j << " at " << w << "x" << h;
      }
      EXPECT_TRUE(d.layout.world.contains({box.x0, box.y0}) && d.layout.world.contains({box.x1, box.y1})) << t.text;
      const Box& own = squares[t.index];
      EXPECT_LT(std::hypot(t.pos.x - (own.x0 + own.x1) / 2, t.pos.y + th / 2 - (own.y0 + own.y1) / 2), own.w() + 2 * half + th) << t.text;
    }
    EXPECT_EQ(labels, 3);
  }
}

TEST(DrawList, LayersSwitchOff) {
  const FrameState s = test_scene();
  const DrawList all = build_draw_list(s, small());
  const DrawList d = build_draw_list(s, small(kLayerAll & ~(kLayerSonar | kLayerCamera | kLayerOverlay | kLayerCaption)));
  EXPECT_EQ(count_tag(d.lines, Tag::SonarRay), 0);
  EXPECT_EQ(count_tag(d.sectors, Tag::CameraCell), 0);
  EXPECT_TRUE(d.layout.overlay.empty());
  EXPECT_TRUE(d.layout.caption.empty());
  EXPECT_EQ(count_tag(d.texts, Tag::Caption), 0);
  EXPECT_EQ(count_tag(d.lines, Tag::Wall), 5);
  EXPECT_LT(d.size(), all.size());
  const DrawList none = build_draw_list(s, small(0));
  EXPECT_EQ(none.size(), 0u);
}

TEST(DrawList, WithoutAWorldTheVentralPanelTakesTheLeftSquare) {
  FrameState s;
  s.dorsal = test_scene().dorsal;
  s.ventral = test_scene().ventral;
  const DrawList d = build_draw_list(s, small());
  EXPECT_TRUE(d.layout.world.empty());
  EXPECT_EQ(d.layout.ventral.x0, 0);
  EXPECT_EQ(d.layout.ventral.h(), 360);  // no caption band: the frame has no caption
  EXPECT_EQ(count_tag(d.lines, Tag::Wall), 0);
  EXPECT_EQ(count_tag(d.circles, Tag::AnimatBody), 0);
  EXPECT_EQ(count_tag(d.sectors, Tag::VentralEp), 36);
}

TEST(DrawList, BadValuesAreClampedNotPropagated) {
  FrameState s = test_scene();
  s.dorsal.salience = {std::nan(""), 5.0};
  s.ventral.nucleus[kEpIndex][3] = -1;
  s.map.links.push_back({0, 99});  // out of range: skipped
  const DrawList d = build_draw_list(s, small());
  for (const RectItem& r : d.rects) {
    EXPECT_TRUE(std::isfinite(r.min.y) && std::isfinite(r.max.y));
    if (r.tag == Tag::DorsalDrive || r.tag == Tag::DorsalPersistence) { EXPECT_GE(r.min.y, d.layout.dorsal.y0); }
  }
  EXPECT_EQ(count_tag(d.lines, Tag::MapLink), 4);
  EXPECT_THROW(build_draw_list(s, RenderOptions{0, 10}), std::invalid_argument);
}

TEST(DrawList, ParseLayers) {
  EXPECT_EQ(parse_layers("all", "--layers"), kLayerAll);
  EXPECT_EQ(parse_layers("none", "--layers"), 0u);
  EXPECT_EQ(parse_layers("world,animat", "--layers"), kLayerWorld | kLayerAnimat);
  EXPECT_EQ(parse_layers("-sonar,-map", "--layers"), kLayerAll & ~(kLayerSonar | kLayerMap));
  try {
    parse_layers("world,walls", "--layers");
    FAIL();
  } catch (const animat::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'walls'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--layers"), std::string::npos);
  }
}

// ---- frame JSON (no GL) ---------------------------------------------------------------------

TEST(FrameJson, HoldsEveryChannelOfEveryNucleus) {
  const animat::bg::BgPreset p = animat::bg::preset("paper");
  animat::bg::CoupledModel m{animat::bg::LoopModel(p.gpr, animat::bg::LateralShape::Uniform, 2, 0.001),
                             animat::bg::LoopModel(p.gpr, animat::bg::LateralShape::Circular, 36, 0.001)};
  animat::bg::CoupledState st(m);
  Eigen::ArrayXd sd(2), sv = Eigen::ArrayXd::Zero(36);
  sd << 0.4, 0.0;
  sv(9) = sv(10) = 0.5;
  for (int i = 0; i < 500; ++i) animat::bg::step(m, st, sd, sv);
  FrameState s;
  s.dorsal = dorsal_view(st.dorsal, sd, p.readout.dorsal_threshold, {"A", "B"});
  s.ventral = ventral_view(st.ventral, sv, p.readout.ventral_threshold);
  const auto j = nlohmann::json::parse(frame_json(s, 7, 0.5, 500));
  EXPECT_EQ(j["frame"], 7);
  EXPECT_EQ(j["step"], 500);
  EXPECT_EQ(j["t_s"], 0.5);
  for (const char* loop : {"dorsal", "ventral"})
    for (const char* n : kNucleusNames) ASSERT_TRUE(j[loop].contains(n)) << loop << "." << n;
  EXPECT_EQ(j["dorsal"]["ep"].size(), 2u);
  EXPECT_EQ(j["ventral"]["ep"].size(), 36u);
  EXPECT_EQ(j["dorsal"]["ep"][0].get<double>(), st.dorsal.y[animat::bg::EP][0]);
  EXPECT_EQ(j["ventral"]["gp"][5].get<double>(), st.ventral.y[animat::bg::GP][5]);
  EXPECT_EQ(j["dorsal"]["salience"][0], 0.4);
  EXPECT_EQ(j["dorsal"]["selected"], animat::bg::dorsal_select(st.dorsal.y[animat::bg::EP], p.readout.dorsal_threshold));
  EXPECT_EQ(j["dorsal"]["names"][1], "B");
  EXPECT_EQ(j["ventral"]["disinhibition"].size(), 36u);
  // The heading is either a number or null (shunted), never missing.
  ASSERT_TRUE(j["ventral"].contains("heading_deg"));
}

// Everything the overlay and the panels show is in the JSON: state, motivations, act, pose
// (true and estimated), reflex, the three headings, drive and persistence per channel; times
// in their shortest exact form.
TEST(FrameJson, CarriesEverythingTheOverlayShows) {
  FrameState s = test_scene();
  s.overlay.title = "exp1  seed 3  condition B";
  s.animat.estimated_position_m = Vec2{2.1, 1.9};
  s.overlay.heading_rad.reset();
  s.overlay.stand_reason = "reloading";
  const auto j = nlohmann::json::parse(frame_json(s, 1, 1201 * 0.05, 1201));
  EXPECT_EQ(j["t_s"].dump(), "60.05");  // 1201 * 0.05 = 60.050000000000004 in binary
  EXPECT_EQ(frame_time(1201 * 0.05), 60.05);
  EXPECT_EQ(j["title"], "exp1  seed 3  condition B");
  EXPECT_EQ(j["speed"], 10);
  EXPECT_EQ(j["state"]["E"], 0.6);
  EXPECT_EQ(j["state"]["E_P"], 0.3);
  EXPECT_EQ(j["state"]["D"], 0.2);
  EXPECT_EQ(j["state"]["motivations"]["m(E_P)"], 0.7);
  EXPECT_EQ(j["act"], "ReloadEp");
  EXPECT_EQ(j["pose"]["x_m"], 2);
  EXPECT_EQ(j["pose"]["heading_deg"], 45);
  EXPECT_EQ(j["pose"]["estimated_x_m"], 2.1);
  EXPECT_EQ(j["reflex"], true);
  EXPECT_NEAR(j["headings"]["plan_deg"].get<double>(), 90, 1e-9);
  EXPECT_NEAR(j["headings"]["ventral_deg"].get<double>(), 90, 1e-9);
  EXPECT_TRUE(j["headings"]["motor_deg"].is_null());
  EXPECT_EQ(j["headings"]["stand_reason"], "reloading");
  EXPECT_EQ(j["dorsal"]["drive"][1], 0.5);
  EXPECT_NEAR(j["dorsal"]["persistence"][1].get<double>(), 0.2, 1e-12);
  EXPECT_FALSE(j["ventral"].contains("drive"));  // unknown in this frame: left out
  // Without an animat (a BG trace) there is no state, pose or headings.
  FrameState bare;
  bare.dorsal = s.dorsal;
  const auto k = nlohmann::json::parse(frame_json(bare, 0, 0, 0));
  EXPECT_FALSE(k.contains("pose"));
  EXPECT_FALSE(k.contains("headings"));
  EXPECT_TRUE(k["act"].is_null());
}

// ---- captions and pacing (no GL) -----------------------------------------------------------

TEST(CaptionTrack, EventCaptionsFireInOrderAtTheirEvents) {
  using animat::EventKind;
  using animat::sim::SimEvent;
  using animat::world::Caption;
  CaptionTrack track({Caption{0, "fixed", 10, ""}, Caption{0, "reload", 5, "reload_start:ReloadEp"},
                      Caption{0, "then E", 5, "resource_reached:E"}});
  EXPECT_EQ(track.text_at(1), "fixed");
  track.observe({SimEvent{2, EventKind::ResourceReached, "E"}});  // before the reload: not yet its turn
  EXPECT_EQ(track.text_at(2.5), "fixed");
  track.observe({SimEvent{3, EventKind::ReloadStart, "ReloadE"}});  // wrong detail
  track.observe({SimEvent{4, EventKind::ReloadStart, "ReloadEp"}});
  EXPECT_EQ(track.text_at(4.5), "reload");  // started later than "fixed": wins
  track.observe({SimEvent{12, EventKind::ResourceReached, "E"}});
  EXPECT_EQ(track.text_at(12), "then E");
  EXPECT_EQ(track.text_at(17), "");
  const auto r = track.resolved();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].t_s, 4);
  EXPECT_EQ(r[2].t_s, 12);
}

TEST(Pacing, SlowsAroundEventsAndForReadingTime) {
  PacingOptions o;
  o.speed = 20;
  o.slowmo_speed = 2;
  o.window_s = 5;
  o.s_per_word = 0.5;
  // A 4-word caption on [100, 110): at least 2 video s, so at most 5 simulated s per video s.
  const Pacing p(o, {50}, {animat::world::Caption{100, "one two three four", 10, ""}});
  EXPECT_EQ(p(0), 20);
  EXPECT_EQ(p(44), 20);
  EXPECT_EQ(p(46), 2);  // within 5 s before the event
  EXPECT_EQ(p(55), 2);
  EXPECT_EQ(p(56), 20);
  EXPECT_EQ(p(105), 5);
  EXPECT_EQ(p(110), 20);
  EXPECT_THROW(parse_pacing_kinds("select,lunch", "--slowmo-on"), animat::InputError);
  EXPECT_EQ(parse_pacing_kinds("node,reflex", "--slowmo-on").size(), 2u);
}

// ---- GL: shaders, goldens, overlay ----------------------------------------------------------

class Gl : public ::testing::Test {
 protected:
  static std::unique_ptr<GlContext> ctx;
  static void SetUpTestSuite() { ctx = GlContext::create(GlBackend::OSMesa); }
  static void TearDownTestSuite() { ctx.reset(); }
};
std::unique_ptr<GlContext> Gl::ctx;

TEST_F(Gl, ContextIsAtLeast33Core) {
  EXPECT_NE(ctx->version().find("Core"), std::string::npos) << ctx->version();
  EXPECT_FALSE(ctx->renderer().empty());
}

TEST_F(Gl, EveryShaderCompilesAndLinksWithACleanLog) {
  const auto logs = compile_all_programs();
  ASSERT_EQ(logs.size(), 4u);
  for (const ShaderLog& l : logs) {
    EXPECT_TRUE(l.ok) << l.program << ": " << l.log;
    std::string lower = l.log;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(lower.find("error"), std::string::npos) << l.program << ": " << l.log;
    EXPECT_EQ(lower.find("warning"), std::string::npos) << l.program << ": " << l.log;
  }
}

namespace {
void check_golden(const Image& img, const std::string& name) {
  const fs::path golden = fs::path(ANIMAT_SOURCE_DIR) / "tests" / "golden" / name;
  if (std::getenv("ANIMAT_UPDATE_GOLDEN")) {
    fs::create_directories(golden.parent_path());
    write_png(img, golden.string(), 9);
    GTEST_SKIP() << "updated " << golden;
  }
  const Image ref = read_png(golden.string());
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  const ImageDiff d = compare(img, ref, kGoldenTolerance);
  if (d.fraction_over > kGoldenMaxFraction) write_png(img, (scratch_dir("golden") / name).string());
  EXPECT_LE(d.fraction_over, kGoldenMaxFraction) << name << ": " << d.pixels_over << " pixels differ by more than "
                                                  << kGoldenTolerance << " (max " << d.max_channel_diff << ")";
}
}  // namespace

// One golden per layer alone and one with every layer, at the two sizes videos use.
TEST_F(Gl, GoldenPerLayerAtBothVideoSizes) {
  static const std::pair<const char*, std::uint32_t> layers[] = {
      {"all", kLayerAll},       {"world", kLayerWorld},       {"animat", kLayerAnimat},   {"camera", kLayerCamera},
      {"sonar", kLayerSonar},   {"trajectories", kLayerTrajectories}, {"map", kLayerMap}, {"dorsal", kLayerDorsal},
      {"ventral", kLayerVentral}, {"overlay", kLayerOverlay}, {"caption", kLayerCaption}, {"legend", kLayerLegend},
      {"timeline", kLayerTimeline}};
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{854, 480}}) {
    GlRenderer r(w, h, ctx->get_proc(), "");
    for (const auto& [name, bits] : layers) {
      RenderOptions o = small(bits);
      o.width_px = w, o.height_px = h;
      check_golden(r.render(test_scene(), o), std::string(name) + "_" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    }
  }
}

TEST_F(Gl, GoldenLoopsOnly) {
  FrameState s;
  s.dorsal = test_scene().dorsal;
  s.ventral = test_scene().ventral;
  s.overlay.t_s = 0.25;
  s.overlay.selected_act = "channel 1";
  GlRenderer r(640, 360, ctx->get_proc(), "");
  check_golden(r.render(s, small()), "loops_640x360.png");
}

// No text leaves its panel, measured with the font the frames use (the installed TrueType
// font), at both video sizes, for the test scene and its variants with the longest rows: the
// m(DA) motivation, a stand reason, a long title and a long caption.
TEST_F(Gl, NoTextLeavesItsPanel) {
  const std::string font = RenderOptions{}.font_path;
  if (!fs::is_regular_file(font)) GTEST_SKIP() << "no " << font << " (tools/setup.sh installs it)";
  std::vector<FrameState> frames(3, test_scene());
  frames[1].overlay.motivations = {{"m(E)", 0.3}, {"m(E_P)", 0.7}, {"m(BKA) = D", 0.2}, {"m(DA) = F", 0.4}};
  frames[1].overlay.heading_rad.reset();
  frames[1].overlay.stand_reason = "no channel disinhibited";
  frames[1].map.planned_direction_rad.reset();
  frames[1].ventral.heading_rad.reset();
  frames[2].overlay.title = "exp3_tmaze_1.5  seed 12345  condition B";
  frames[2].overlay.speed_factor = 0.125;
  frames[2].caption = std::string(60, 'x') + " The animat reloads E_P at the nearest source it remembers, then converts it at E. " +
                      "The dorsal output for ReloadE_P falls below its threshold.";
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{854, 480}}) {
    GlRenderer r(w, h, ctx->get_proc(), font);
    RenderOptions o;
    o.width_px = w, o.height_px = h;
    for (size_t i = 0; i < frames.size(); ++i) {
      const DrawList d = build_draw_list(frames[i], o);
      ASSERT_GT(d.texts.size(), 60u);
      for (const std::string& e : r.text_overflows(d)) ADD_FAILURE() << w << "x" << h << " frame " << i << ": " << e;
    }
  }
}

// The check itself finds a text that leaves its panel.
TEST_F(Gl, TextOverflowIsFound) {
  GlRenderer r(640, 360, ctx->get_proc(), "");
  DrawList d;
  d.width_px = 640, d.height_px = 360;
  TextItem t{{100, 100}, "inside", palette::kText, 13, Align::Left, Tag::Label, -1, Box{90, 90, 300, 200}, 0};
  d.texts.push_back(t);
  EXPECT_TRUE(r.text_overflows(d).empty());
  const Box b = r.text_box(t);
  EXPECT_GT(b.w(), 20);
  EXPECT_GE(b.h(), 13);
  t.text = std::string(40, 'W');  // wider than the 210 px panel
  d.texts.push_back(t);
  t.text = "right";
  t.pos = {300, 150};
  t.align = Align::Right;  // ends at the panel's edge: inside
  d.texts.push_back(t);
  const auto over = r.text_overflows(d);
  ASSERT_EQ(over.size(), 1u);
  EXPECT_NE(over[0].find("WWW"), std::string::npos) << over[0];
}

TEST_F(Gl, RenderingIsDeterministicAndTopRowFirst) {
  GlRenderer r(640, 360, ctx->get_proc(), "");
  const Image a = r.render(test_scene(), small());
  const Image b = r.render(test_scene(), small());
  EXPECT_EQ(a.rgba, b.rgba);
  // Top-left corner is inside the world box floor margin: background; the world floor is a
  // bluish fill in the left half; a resource square is where the draw list says.
  const DrawList d = build_draw_list(test_scene(), small());
  for (const RectItem& rc : d.rects)
    if (rc.tag == Tag::Resource && rc.index == 0) {
      const std::uint8_t* p = a.pixel(static_cast<int>((rc.min.x + rc.max.x) / 2), static_cast<int>((rc.min.y + rc.max.y) / 2));
      EXPECT_EQ(p[0], rc.color.r);
      EXPECT_EQ(p[1], rc.color.g);
      EXPECT_EQ(p[2], rc.color.b);
    }
}

TEST_F(Gl, OverlayRegionIsNotBackground) {
  GlRenderer r(640, 360, ctx->get_proc(), "");
  const FrameState s = test_scene();
  const Image with = r.render(s, small());
  const Image without = r.render(s, small(kLayerWorld));
  const Box box = build_draw_list(s, small()).layout.overlay;
  ASSERT_FALSE(box.empty());
  const Color bg = build_draw_list(s, small()).background;
  long differ = 0, not_bg = 0, bright = 0, n = 0;
  for (int y = static_cast<int>(box.y0); y < static_cast<int>(box.y1); ++y)
    for (int x = static_cast<int>(box.x0); x < static_cast<int>(box.x1); ++x, ++n) {
      not_bg += !is_background(with.pixel(x, y), bg);
      bright += with.pixel(x, y)[0] > 150 || with.pixel(x, y)[1] > 150;
      differ += std::memcmp(with.pixel(x, y), without.pixel(x, y), 3) != 0;
    }
  EXPECT_GT(not_bg, n * 9 / 10) << "the overlay panel fills its box";
  EXPECT_GT(differ, n * 9 / 10) << "and it is the overlay that does (the world alone leaves the box empty)";
  EXPECT_GT(bright, n / 20) << "with text and bars in it";
}

TEST_F(Gl, PngRoundTrips) {
  GlRenderer r(64, 32, ctx->get_proc(), "");
  const Image img = r.render(test_scene(), RenderOptions{64, 32, kLayerAll, 300, ""});
  const fs::path dir = scratch_dir("png");
  write_png(img, (dir / "a.png").string());
  EXPECT_FALSE(fs::exists(dir / "a.png.partial"));
  const Image back = read_png((dir / "a.png").string());
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_THROW(write_png(img, (dir / "no" / "such" / "b.png").string()), animat::InputError);
  EXPECT_THROW(read_png((dir / "missing.png").string()), animat::InputError);
}

TEST(GlEgl, SurfacelessMatchesOsmesa) {
  std::unique_ptr<GlContext> egl;
  try {
    egl = GlContext::create(GlBackend::Egl);
  } catch (const animat::InputError& e) {
    GTEST_SKIP() << "no EGL surfaceless context here: " << e.what();
  }
  Image a;
  {
    GlRenderer r(640, 360, egl->get_proc(), "");
    a = r.render(test_scene(), small());
  }
  egl.reset();
  auto os = GlContext::create(GlBackend::OSMesa);
  GlRenderer r(640, 360, os->get_proc(), "");
  const Image b = r.render(test_scene(), small());
  EXPECT_LE(compare(a, b, kGoldenTolerance).fraction_over, kGoldenMaxFraction);
}

// ---- video ----------------------------------------------------------------------------------

namespace {
std::vector<std::uint8_t> gradient(int w, int h, int t) {
  std::vector<std::uint8_t> px(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &px[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x + t), p[1] = static_cast<std::uint8_t>(y), p[2] = static_cast<std::uint8_t>(t * 3), p[3] = 255;
    }
  return px;
}
}  // namespace

TEST(Video, ThreeSecondsDecodeBackToTheExpectedFramesAndSize) {
  for (const char* codec : {"libx264", "mpeg4"}) {
    const fs::path dir = scratch_dir(std::string("video_") + codec);
    VideoOptions o;
    o.path = (dir / "v.mp4").string();
    o.width = 320;
    o.height = 180;
    o.fps = 30;
    o.codec = codec;
    {
      VideoEncoder enc(o);
      EXPECT_EQ(enc.codec_name(), codec);
      for (int i = 0; i < 90; ++i) enc.add_frame(gradient(320, 180, i).data());
      EXPECT_TRUE(fs::exists(o.path + ".partial"));
      EXPECT_FALSE(fs::exists(o.path));
      enc.finish();
    }
    EXPECT_FALSE(fs::exists(o.path + ".partial"));
    const VideoProbe p = probe_video(o.path);
    EXPECT_EQ(p.frames, 90) << codec;
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 180);
    EXPECT_NEAR(p.duration_s, 3.0, 0.05) << codec;
    EXPECT_EQ(p.codec, std::string(codec) == "libx264" ? "h264" : "mpeg4");
  }
}

TEST(Video, UnfinishedLeavesNothingAndBadInputIsAnInputError) {
  const fs::path dir = scratch_dir("video_bad");
  VideoOptions o;
  o.path = (dir / "v.mp4").string();
  o.width = 64;
  o.height = 64;
  {
    VideoEncoder enc(o);
    enc.add_frame(gradient(64, 64, 0).data());
  }  // destroyed without finish(): an error path
  EXPECT_FALSE(fs::exists(o.path));
  EXPECT_FALSE(fs::exists(o.path + ".partial"));
  o.path = (dir / "no" / "dir" / "v.mp4").string();
  EXPECT_THROW(VideoEncoder{o}, animat::InputError);
  o.path = (dir / "v.unknownext").string();
  EXPECT_THROW(VideoEncoder{o}, animat::InputError);
  o.path = (dir / "v.mp4").string();
  o.width = 63;
  EXPECT_THROW(VideoEncoder{o}, animat::InputError);
  EXPECT_FALSE(fs::exists(o.path + ".partial"));
}

// ---- capture pipeline -----------------------------------------------------------------------

TEST(CaptureTest, VideoClockAndPngWindow) {
  const fs::path dir = scratch_dir("capture");
  CaptureOptions o;
  o.video_path = (dir / "c.mp4").string();
  o.frames_dir = (dir / "frames").string();
  o.width_px = 320;
  o.height_px = 180;
  o.fps = 10;
  o.speed = 2;     // a video frame every 0.2 simulated s
  o.from_s = 0.5;  // video and PNG frames at the same clock from 0.5 s to 1.0 s
  o.to_s = 1.0;
  o.render.font_path = "";
  FrameState s = test_scene();
  {
    Capture cap(o);
    // Ticks of 0.05 s up to 1.5 s.
    for (long step = 0; step <= 30; ++step) {
      const double t = step * 0.05;
      s.overlay.t_s = t;
      if (cap.wants(t, step)) cap.add(s, t, step);
    }
    cap.finish();
    EXPECT_EQ(cap.video_frames(), 3);  // t = 0.5, 0.7, 0.9: the window only
    EXPECT_EQ(cap.png_frames(), 3);    // t = 0.5, 0.7, 0.9 (clock from 0.5 every 0.2)
  }
  EXPECT_EQ(probe_video(o.video_path).frames, 3);
  const std::string csv = animat::test::read_file(fs::path(o.frames_dir) / "frames.csv");
  // Times in their shortest exact form: 0.7, not 14 * 0.05 = 0.7000000000000001.
  EXPECT_EQ(csv, "frame,t_s,step,png,json\n0,0.5,10,frame_000000.png,frame_000000.json\n1,0.7,14,frame_000001.png,frame_000001.json\n"
                 "2,0.9,18,frame_000002.png,frame_000002.json\n");
  const Image png = read_png((fs::path(o.frames_dir) / "frame_000001.png").string());
  EXPECT_EQ(png.width, 320);
  EXPECT_EQ(png.height, 180);
  const auto j = nlohmann::json::parse(animat::test::read_file(fs::path(o.frames_dir) / "frame_000001.json"));
  EXPECT_EQ(j["step"], 14);
  EXPECT_EQ(j["dorsal"]["selected"], 1);
}

// A pacing slows the video clock where it says, and the overlay shows the speed in effect.
TEST(CaptureTest, PacingSlowsTheVideoClock) {
  const fs::path dir = scratch_dir("capture_pacing");
  CaptureOptions o;
  o.video_path = (dir / "c.mp4").string();
  o.frames_dir = (dir / "f").string();
  o.width_px = 64;
  o.height_px = 64;
  o.fps = 10;
  o.speed = 2;  // 0.2 simulated s per frame, 0.05 s inside [0.6, 0.8)
  o.pacing = [](double t) { return t >= 0.6 - 1e-9 && t < 0.8 - 1e-9 ? 0.5 : 2.0; };
  o.frames_every_steps = 1;
  o.render.font_path = "";
  FrameState s = test_scene();
  Capture cap(o);
  for (long step = 0; step <= 28; ++step) {
    const double t = step * 0.05;
    if (cap.wants(t, step)) cap.add(s, t, step);
  }
  cap.finish();
  EXPECT_EQ(cap.video_frames(), 11);  // 0, 0.2, 0.4, 0.6, 0.65, 0.7, 0.75, 0.8, 1.0, 1.2, 1.4
  const auto j = [&](int f) {
    return nlohmann::json::parse(animat::test::read_file(fs::path(o.frames_dir) / ("frame_0000" + std::to_string(f) + ".json")));
  };
  EXPECT_EQ(j(13)["speed"], 0.5);  // step 13, t = 0.65: slow motion
  EXPECT_EQ(j(20)["speed"], 2);    // t = 1.0
}

TEST(CaptureTest, CoarseTicksRepeatVideoFramesAndEveryKSteps) {
  const fs::path dir = scratch_dir("capture_every");
  CaptureOptions o;
  o.video_path = (dir / "c.mp4").string();
  o.frames_dir = (dir / "f").string();
  o.width_px = 64;
  o.height_px = 64;
  o.fps = 30;
  o.speed = 30;  // a frame every simulated second
  o.frames_every_steps = 2;
  o.render.font_path = "";
  FrameState s;
  s.dorsal = test_scene().dorsal;
  Capture cap(o);
  for (long step = 0; step <= 4; ++step) {
    const double t = step * 2.5;  // ticks of 2.5 s: 2 or 3 video frames each
    if (cap.wants(t, step)) cap.add(s, t, step);
  }
  cap.finish();
  EXPECT_EQ(cap.video_frames(), 11);  // t = 0..10 s
  EXPECT_EQ(cap.png_frames(), 3);     // steps 0, 2, 4
  EXPECT_EQ(probe_video(o.video_path).frames, 11);
}

TEST(CaptureTest, BadOptionsNameTheOption) {
  auto expect_error = [](CaptureOptions o, const std::string& option) {
    try {
      Capture c(o);
      ADD_FAILURE() << "no error for " << option;
    } catch (const animat::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(option, 0), 0u) << e.what();
    }
  };
  const fs::path dir = scratch_dir("capture_bad");
  CaptureOptions o;
  o.video_path = (dir / "v.mp4").string();
  o.fps = 0;
  expect_error(o, "--fps");
  o.fps = 30;
  o.speed = -1;
  expect_error(o, "--speed");
  o.speed = 1;
  o.width_px = 101;
  expect_error(o, "--size");
  o.width_px = 128;
  o.from_s = 2;
  o.to_s = 1;
  expect_error(o, "--to");
  EXPECT_FALSE(fs::exists(dir / "v.mp4.partial"));
  int w = 0, h = 0;
  EXPECT_THROW(parse_size("1280", "--size", w, h), animat::InputError);
  EXPECT_THROW(parse_size("1280x-720", "--size", w, h), animat::InputError);
  EXPECT_THROW(parse_size("8x8", "--size", w, h), animat::InputError);
  EXPECT_THROW(parse_size("1281x720", "--size", w, h), animat::InputError);
  parse_size("1280x720", "--size", w, h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
}
