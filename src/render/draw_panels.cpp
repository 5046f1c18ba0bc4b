// The BG panels of the draw list (draw_list.hpp): the dorsal bars, the ventral polar plot and
// the channel-disinhibition timeline. Every quantity drawn has a scale to read it off:
//  - dorsal: the salience bar is split into drive (external input) and persistence (the
//    thalamo-cortical feedback, 0.4 P), on an axis with ticks; EP/SNr beside it; the values are
//    printed under the bars, and a zoomed strip (0 .. 4 T) shows the outputs against the dorsal
//    threshold T, which is too close to 0 to see on the main axis;
//  - ventral: three rings (salience, EP/SNr on 0..1 with circles at 0, 0.5 and 1, the margin
//    below the threshold (T - y) / T), the threshold circle and its value, the three headings;
//  - timeline: a raster of every channel's margin below the threshold over the last seconds
//    (cyan: disinhibited, brighter with the margin; dim gray: within 10 % above T), the cursor
//    (now) at the right edge.
#include "render/draw_builder.hpp"

namespace animat::render::detail {

namespace {

double finite_or0(double v) { return std::isfinite(v) ? v : 0.0; }

// Two significant digits ("0.0064", "0.19", "0"): enough to compare an output with T.
std::string value_text(double v) { return fmt("%.2g", finite_or0(v)); }

void no_state(Builder& b, Box box) {
  b.text({(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2}, "no BG state in this frame", 13, Align::Centre);
}

// The zoomed strip of the dorsal panel: EP/SNr of each channel on 0 .. 4 T, the threshold line
// at T; a channel whose output is below T is selected.
void dorsal_zoom(Builder& b, const DorsalView& v, Box z, float group, float x0) {
  const float s = b.s;
  const double T = v.threshold > 0 ? v.threshold : 1e-3, top = 4 * T;
  auto y_of = [&](double y) { return static_cast<float>(z.y1 - std::clamp(finite_or0(y) / top, 0.0, 1.0) * z.h()); };
  b.rect(z, palette::kPlotArea, kZPanel, Tag::DorsalZoom);
  const float ty = y_of(T);
  b.line({z.x0, ty}, {z.x1, ty}, 1.5f * s, palette::kThreshold, kZDataTop, Tag::DorsalThreshold, 1);
  b.text({z.x0 - 3 * s, ty - b.px(11) / 2}, "T", 11, Align::Right, palette::kThreshold);
  b.text({z.x0 - 3 * s, z.y0 - b.px(11) / 2}, "4T", 11, Align::Right, palette::kDimText);
  const auto& ep = v.ep();
  for (int k = 0; k < v.channels() && k < static_cast<int>(ep.size()); ++k) {
    const float cx = x0 + (k + 0.5f) * group, w = std::min(group * 0.25f, 24 * s);
    const bool below = finite_or0(ep[k]) < v.threshold;
    b.rect({cx - w, y_of(ep[k]), cx + w, z.y1}, below ? palette::kDisinhibited : palette::kEpOut, kZData, Tag::DorsalZoom, k);
  }
}

}  // namespace

float Builder::begin_panel(Box b, const std::string& title) {
  panel = b;
  rect(b, palette::kPanel, kZPanel, Tag::Panel);
  text({b.x0 + 8 * s, b.y0 + 5 * s}, title, 15);
  return b.y0 + 5 * s + row(15);
}

void build_dorsal(Builder& b, const DorsalView& v, Box box) {
  const float s = b.s;
  const float top_y = b.begin_panel(box, "dorsal loop: acts");
  const int n = v.channels();
  if (n == 0) return no_state(b, box);
  const float r11 = b.row(11), r13 = b.row(12);
  const float axis_w = std::max(26 * s, b.px(11) * 1.9f);
  // From the bottom: value rows, the zoom strip with its title, the channel names.
  const float values_h = 3 * r11 + 4 * s, zoom_h = std::max(34 * s, 2.6f * r11), zoom_title = r11;
  const Box values{box.x0 + axis_w, box.y1 - values_h, box.x1 - 8 * s, box.y1 - 2 * s};
  const Box zoom{box.x0 + axis_w + 4 * s, values.y0 - zoom_h - 2 * s, box.x1 - 10 * s, values.y0 - 2 * s};
  const float names_y = zoom.y0 - zoom_title - r13 - 2 * s;
  const Box area{box.x0 + axis_w + 4 * s, top_y + r11 / 2, box.x1 - 10 * s, names_y - 3 * s};
  const float group = area.w() / n;
  const float bar = std::min(group * 0.25f, 34 * s);
  // Outputs live in [0, 1]; saliences can exceed 1 (drive + persistence): the axis grows to
  // the largest salience.
  double top = 1.0;
  for (double x : v.salience) top = std::max(top, finite_or0(x));
  auto y_of = [&](double x) { return static_cast<float>(area.y1 - std::clamp(finite_or0(x) / top, 0.0, 1.0) * area.h()); };
  for (double t : {0.0, 0.25 * top, 0.5 * top, 0.75 * top, top}) {
    const float y = y_of(t);
    b.line({area.x0, y}, {area.x1, y}, 1, t == 0 ? palette::kAxis : palette::kGrid, kZPanel, Tag::Axis);
    if (t == 0 || t == 0.5 * top || t == top)
      b.text({area.x0 - 4 * s, y - b.px(11) / 2}, fmt("%.2g", t), 11, Align::Right, palette::kDimText, Tag::Axis);
  }
  const auto& ep = v.ep();
  for (int k = 0; k < n; ++k) {
    const float cx = area.x0 + (k + 0.5f) * group;
    if (k == v.selected)
      b.rect({cx - group * 0.48f, area.y0, cx + group * 0.48f, names_y + r13}, with_alpha(palette::kDisinhibited, 0.16), kZPanel,
             Tag::DorsalSelected, k);
    // Salience: drive from 0, persistence stacked on top (both from the frame's split).
    const double drive = v.has_drive() ? finite_or0(v.drive[k]) : finite_or0(v.salience[k]);
    b.rect({cx - bar - 2 * s, y_of(drive), cx - 2 * s, area.y1}, palette::kDrive, kZData, Tag::DorsalDrive, k);
    if (v.has_drive())
      b.rect({cx - bar - 2 * s, y_of(v.salience[k]), cx - 2 * s, y_of(drive)}, palette::kPersistence, kZData, Tag::DorsalPersistence, k);
    const double out = k < static_cast<int>(ep.size()) ? ep[k] : 0.0;
    b.rect({cx + 2 * s, y_of(out), cx + bar + 2 * s, area.y1}, palette::kEpOut, kZData, Tag::DorsalEp, k);
    b.line({cx + 2 * s, y_of(v.threshold)}, {cx + bar + 2 * s, y_of(v.threshold)}, 1.5f * s, palette::kThreshold, kZDataTop,
           Tag::DorsalThreshold, 0);
    const std::string name = k < static_cast<int>(v.channel_names.size()) ? v.channel_names[k] : std::to_string(k);
    const bool sel = k == v.selected;
    b.text({cx, names_y}, sel ? name + " *" : name, 12, Align::Centre, sel ? palette::kDisinhibited : palette::kText, Tag::Label, k);
    float y = values.y0;
    if (v.has_drive()) {
      b.text({cx, y}, "drive " + value_text(drive), 11, Align::Centre, palette::kDrive, Tag::Label, k);
      b.text({cx, y + r11}, "pers. " + value_text(v.persistence(k)), 11, Align::Centre, palette::kPersistence, Tag::Label, k);
    } else {
      b.text({cx, y}, "sal. " + value_text(v.salience[k]), 11, Align::Centre, palette::kDrive, Tag::Label, k);
    }
    y += 2 * r11;
    b.text({cx, y}, "out " + value_text(out), 11, Align::Centre, sel ? palette::kDisinhibited : palette::kEpOut, Tag::Label, k);
  }
  b.text({zoom.x0, zoom.y0 - zoom_title - 1 * s}, "near 0: T = " + value_text(v.threshold), 11, Align::Left,
         palette::kDimText, Tag::DorsalZoom);
  dorsal_zoom(b, v, zoom, group, area.x0);
}

void build_ventral(Builder& b, const FrameState& st, Box box) {
  const VentralView& v = st.ventral;
  const float s = b.s;
  const float top_y = b.begin_panel(box, "ventral loop: directions");
  const int n = v.channels();
  if (n == 0) return no_state(b, box);
  const float r11 = b.row(11), r12 = b.row(12);
  const float text_h = 2 * r12 + 4 * s;
  const float label_h = r11;  // the 90 deg label above the plot, the 270 one below
  const float cy = (top_y + box.y1 - text_h) / 2;
  const float side_w = b.px(11) * 2.2f;  // "180" to the left
  const float R = std::max(10.0f, std::min(box.w() / 2 - side_w - 6 * s, (box.y1 - text_h - top_y) / 2 - label_h - 2 * s));
  const P2 c{(box.x0 + box.x1) / 2, cy};
  // Radii: salience bars grow outward from r_s0 to r_s1 (0 .. max(1, largest salience));
  // EP/SNr from r_e0 (y = 0) to r_e1 (y = 1); the margin below the threshold, (T - y) / T,
  // from r_d0 outward to R.
  const float r_s0 = 0.10f * R, r_s1 = 0.36f * R, r_e0 = 0.40f * R, r_e1 = 0.80f * R, r_d0 = 0.84f * R;
  const double step = 2 * kPi / n;
  const auto& ep = v.ep();
  double sal_top = 1.0;
  for (double x : v.salience) sal_top = std::max(sal_top, finite_or0(x));
  for (int k = 0; k < n; ++k) {
    const double mid = v.channel0_rad + k * step;
    const float a0 = screen_angle(mid + step * 0.42), a1 = screen_angle(mid - step * 0.42);
    const double sal = std::clamp(finite_or0(v.salience[k]) / sal_top, 0.0, 1.0);
    if (sal > 0) b.sector(c, r_s0, r_s0 + static_cast<float>(sal) * (r_s1 - r_s0), a0, a1, palette::kDrive, kZData, Tag::VentralSalience, k);
    if (k >= static_cast<int>(ep.size())) continue;
    const double y = clamp01(ep[k]);
    const bool below = finite_or0(ep[k]) < v.threshold;
    b.sector(c, r_e0, r_e0 + static_cast<float>(y) * (r_e1 - r_e0), a0, a1, below ? palette::kDisinhibited : palette::kEpOut, kZData,
             Tag::VentralEp, k);
    const double margin = v.threshold > 0 ? (v.threshold - finite_or0(ep[k])) / v.threshold : 0.0;
    if (margin > 0)
      b.sector(c, r_d0, r_d0 + static_cast<float>(clamp01(margin)) * (R - r_d0) + 1, a0, a1, palette::kDisinhibited, kZData,
               Tag::VentralDisinhibition, k);
  }
  // Radial scale of EP/SNr: circles at 0, 0.5 and 1 with their values along the 45 deg ray.
  for (double y : {0.0, 0.5, 1.0}) {
    const float r = r_e0 + static_cast<float>(y) * (r_e1 - r_e0);
    b.circle(c, r + 0.5f, r - 0.5f, palette::kGrid, kZPanel, Tag::Axis);
  }
  b.text(polar(c, kPi / 4, r_e1 + 2 * s), "1", 11, Align::Left, palette::kDimText, Tag::Axis);
  b.text(polar(c, kPi / 4, r_e0 - b.px(11)), "0", 11, Align::Right, palette::kDimText, Tag::Axis);
  b.circle(c, r_s0, r_s0 - 1, palette::kAxis, kZPanel, Tag::Axis);
  const float rt = r_e0 + static_cast<float>(clamp01(v.threshold)) * (r_e1 - r_e0);
  b.circle(c, rt + 1.0f * s, rt - 1.0f * s, palette::kThreshold, kZDataTop, Tag::VentralThreshold);
  b.text({c.x + R + 4 * s, c.y - b.px(11) / 2}, "0", 11, Align::Left, palette::kDimText);
  b.text({c.x - R - 4 * s, c.y - b.px(11) / 2}, "180", 11, Align::Right, palette::kDimText);
  b.text({c.x, c.y - R - label_h}, "90", 11, Align::Centre, palette::kDimText);
  b.text({c.x, c.y + R + 1 * s}, "270", 11, Align::Centre, palette::kDimText);
  const auto hs = headings(st);
  for (size_t i = 0; i < hs.size(); ++i)
    if (hs[i].rad) b.arrow(c, *hs[i].rad, r_e1 - 6 * s * static_cast<float>(i), 2.5f * s, hs[i].color, kZDataTop, hs[i].tag, 1);
  // Printed: the threshold, and each heading in its colour (two columns).
  const float ty = box.y1 - text_h + 2 * s, cx0 = box.x0 + 8 * s, cx1 = (box.x0 + box.x1) / 2 + 4 * s;
  b.text({cx0, ty}, "T = " + value_text(v.threshold), 12, Align::Left, palette::kThreshold, Tag::VentralThreshold);
  const P2 at[3] = {{cx1, ty}, {cx0, ty + r12}, {cx1, ty + r12}};
  const char* short_name[3] = {"plan", "choice", "motor"};
  for (size_t i = 0; i < hs.size(); ++i) {
    if (i != 1 && !st.animat.present) continue;  // a BG trace: no plan, no motor command
    const std::string val = hs[i].rad ? fmt("%.0f deg", deg360(*hs[i].rad)) : std::string(i == 2 ? "stands" : "none");
    b.text(at[i], std::string(short_name[i]) + " " + val, 12, Align::Left, hs[i].color, hs[i].tag, 1);
  }
}

void build_timeline(Builder& b, const Timeline& t, Box box) {
  const float s = b.s;
  const float top_y = b.begin_panel(box, fmt("channel disinhibition: EP/SNr below T, last %g s", t.span_s));
  if (t.empty()) return;
  const float label_w = std::max(78 * s, b.px(11) * 6.2f), r11 = b.row(11);
  const Box area{box.x0 + label_w, top_y, box.x1 - 10 * s, box.y1 - r11 - 2 * s};
  // Rows: the dorsal channels (each as high as its label), a gap, then the ventral channels
  // from 0 deg (top) to 350 deg.
  const int nd = t.dorsal_channels, nv = t.ventral_channels;
  const float dh = std::max(0.1f * area.h(), b.px(11) + 1), gap = 3 * s;
  const float unit = (area.h() - nd * dh - gap) / std::max(1, nv);
  auto row_box = [&](int ch, float x0, float x1) {
    const float y0 = ch < nd ? area.y0 + dh * ch : area.y0 + nd * dh + gap + (ch - nd) * unit;
    return Box{x0, y0, x1, y0 + (ch < nd ? dh : unit)};
  };
  b.rect(area, palette::kBackground, kZPanel, Tag::Panel);
  const int cols = static_cast<int>(std::lround(t.span_s / t.sample_s));
  const float cw = area.w() / std::max(1, cols);
  const int first = cols - static_cast<int>(t.rows.size());  // columns before the first sample are empty
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const float x0 = area.x0 + (first + static_cast<int>(i)) * cw;
    const auto& r = t.rows[i];
    for (int ch = 0; ch < nd + nv && ch < static_cast<int>(r.size()); ++ch) {
      const double m = r[ch];
      if (!(m > -0.1)) continue;  // output at least 1.1 T: nothing drawn
      // Disinhibited (m > 0): the selection colour, brighter with the margin; just above the
      // threshold (-0.1 < m <= 0): a dim gray, "nearly selected".
      const Color c = m > 0 ? with_alpha(palette::kDisinhibited, 0.45 + 0.55 * clamp01(m)) : with_alpha(palette::kEpOut, 0.2);
      b.rect(row_box(ch, x0, x0 + cw), c, kZData, Tag::TimelineCell, ch);
    }
  }
  b.line({area.x1, area.y0}, {area.x1, area.y1}, 2 * s, palette::kThreshold, kZDataTop, Tag::TimelineCursor);
  for (int ch = 0; ch < nd; ++ch) {
    const Box rb = row_box(ch, area.x0, area.x1);
    b.text({area.x0 - 4 * s, (rb.y0 + rb.y1) / 2 - b.px(11) / 2}, ch == 0 ? "ReloadE" : ch == 1 ? "ReloadE_P" : fmt("act %d", ch), 11,
           Align::Right);
  }
  const Box v0 = row_box(nd, area.x0, area.x1), v1 = row_box(nd + nv - 1, area.x0, area.x1);
  b.text({area.x0 - 4 * s, v0.y0}, "ventral 0 deg", 11, Align::Right, palette::kDimText);
  b.text({area.x0 - 4 * s, v1.y1 - b.px(11)}, fmt("%d deg", 360 - 360 / std::max(1, nv)), 11, Align::Right, palette::kDimText);
  b.text({area.x0, area.y1 + 1 * s}, fmt("-%g s", t.span_s), 11, Align::Left, palette::kDimText);
  b.text({area.x1, area.y1 + 1 * s}, "now", 11, Align::Right, palette::kThreshold, Tag::TimelineCursor);
}

}  // namespace animat::render::detail
