// The ImGui overlay (issue 6: simulated time, E and E_P bars, motivations, D, the selected act
// and heading, the speed factor, small history plots of E, E_P and D) and the caption box.
// Both draw into the current ImGui frame; the offscreen renderer and the live window (issue 7)
// call them the same way.
#pragma once
#include "render/draw_list.hpp"

namespace animat::render {

void draw_overlay(const OverlayValues& v, const Box& box, float scale);
void draw_caption(const std::string& text, const Box& box, float scale);

}  // namespace animat::render
