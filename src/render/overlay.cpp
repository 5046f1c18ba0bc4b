#include "render/overlay.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace animat::render {

namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

void bar(const char* name, double v, ImU32 colour, float width) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.3f", name, v);
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, colour);
  ImGui::ProgressBar(static_cast<float>(std::isfinite(v) ? v : 0.0), ImVec2(width, 0), text);
  ImGui::PopStyleColor();
}

void history(const char* name, const std::vector<float>& h, ImU32 colour, float width, float height) {
  if (h.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_PlotLines, colour);
  char label[64];
  std::snprintf(label, sizeof label, "##%s", name);
  ImGui::TextUnformatted(name);
  ImGui::PlotLines(label, h.data(), static_cast<int>(h.size()), 0, nullptr, 0.0f, 1.0f, ImVec2(width, height));
  ImGui::PopStyleColor();
}

}  // namespace

void draw_overlay(const OverlayValues& v, const Box& box, float scale) {
  const float pad = 3 * scale;
  ImGui::SetNextWindowPos(ImVec2(box.x0 + pad, box.y0 + pad));
  ImGui::SetNextWindowSize(ImVec2(box.w() - 2 * pad, box.h() - 2 * pad));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("##overlay", nullptr, kFixed);
  const float col = (box.w() - 2 * pad) * 0.5f - 12 * scale;
  ImGui::BeginGroup();
  if (!v.title.empty()) ImGui::TextUnformatted(v.title.c_str());
  ImGui::Text("t = %.3f s   (x%g)", v.t_s, v.speed_factor);
  if (v.E) bar("E", *v.E, IM_COL32(250, 200, 40, 255), col);
  if (v.Ep) bar("E_P", *v.Ep, IM_COL32(70, 200, 95, 255), col);
  if (v.D) bar("D", *v.D, IM_COL32(200, 120, 230, 255), col);
  for (const auto& [name, m] : v.motivations) bar(name.c_str(), m, IM_COL32(90, 150, 255, 255), col);
  ImGui::Text("act: %s", v.selected_act.empty() ? "none" : v.selected_act.c_str());
  if (v.heading_rad) {
    double deg = *v.heading_rad * 180.0 / std::numbers::pi;
    deg = std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
    ImGui::Text("heading: %.1f deg", deg);
  } else {
    ImGui::Text("heading: none (%s)", v.stand_reason.c_str());
  }
  ImGui::EndGroup();
  if (!v.E_history.empty() || !v.Ep_history.empty() || !v.D_history.empty()) {
    ImGui::SameLine(col + 20 * scale);
    ImGui::BeginGroup();
    const float h = 28 * scale;
    history("E", v.E_history, IM_COL32(250, 200, 40, 255), col, h);
    history("E_P", v.Ep_history, IM_COL32(70, 200, 95, 255), col, h);
    history("D", v.D_history, IM_COL32(200, 120, 230, 255), col, h);
    ImGui::EndGroup();
  }
  ImGui::End();
}

void draw_caption(const std::string& text, const Box& box, float scale) {
  ImGui::SetNextWindowPos(ImVec2(box.x0, box.y0));
  ImGui::SetNextWindowSize(ImVec2(box.w(), box.h()));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("##caption", nullptr, kFixed);
  ImGui::PushTextWrapPos(box.w() - 10 * scale);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace animat::render
