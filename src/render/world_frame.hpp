// Adapters from the world (src/world) and the senses' Perception (animat/perception.hpp) to
// the renderer's plain FrameState. Ground truth (pose, resource states) is allowed here: only
// the renderer and the metrics see it (MODEL.md §4).
#pragma once
#include "animat/perception.hpp"
#include "render/frame_state.hpp"
#include "world/world.hpp"

namespace animat::render {

// Arena, walls (their gray), resources (type, centre, size, present/absent/exhausted, label)
// and the animat's true pose and radius; overlay time = the world's time.
FrameState world_frame(const world::World& w);

// The camera ring (sector k centred on k * 10 deg allocentric) and the sonar rays (sonar i at
// the measured heading + i * 45 deg, its measured range) of one sensor read.
void fill_perception(FrameState& s, const Perception& p, double sonar_range_max_m = 5.0);

}  // namespace animat::render
