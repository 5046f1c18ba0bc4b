// The JSON written beside each PNG frame: everything the picture shows, so that the overlay
// can be rebuilt from it and one can step through disinhibition frame by frame.
//
//   {"frame": 12, "t_s": 0.6, "step": 12, "title": "exp1  seed 1  condition A",
//    "speed": 20 (simulated s per video s; 0: a still), "caption": "..." ("" when none),
//    "state":  {"E": 0.9, "E_P": 1, "D": 0.05, "motivations": {"m(E)": 0.01, ...}},
//    "act": "ReloadE" | null (the executed dorsal act),
//    "pose":   {"x_m": .., "y_m": .., "heading_deg": .. (ground truth),
//               "estimated_x_m": .., "estimated_y_m": .. (the navigation's estimate)},
//    "reflex": false,
//    "headings": {"plan_deg": 150 | null, "ventral_deg": 235 | null,
//                 "motor_deg": 247.7 | null (after the reflex), "stand_reason": ".." (motor null)},
//    "dorsal":  {"channels": 2, "names": [...], "salience": [...], "drive": [...],
//                "persistence": [...], "d1": [...], "d2": [...], "stn": [...], "gp": [...],
//                "ep": [...], "vl": [...], "trn": [...], "p": [...], "threshold": 0.005,
//                "selected": 0},
//    "ventral": {"channels": 36, "channel0_deg": 0, ..., "threshold": 0.26,
//                "disinhibition": [...], "heading_deg": 95.0 | null,
//                "terms": {"plan": [...], "taxon_E": [...], "taxon_Ep": [...], "danger": [...],
//                          "bka": [...], "expl": [...]} (the drive's terms, summing to "drive")}}
// Parts a frame does not have are left out (a loop without channels; state, pose and headings
// without an animat; drive and persistence when the drive is unknown).
//
// Times are multiples of the tick, so they are written rounded to the nanosecond and then in
// their shortest exact form (60.05, not 60.050000000000004 = 1201 * 0.05): frame_time().
#pragma once
#include <string>

#include "render/frame_state.hpp"

namespace animat::render {

std::string frame_json(const FrameState& s, long frame, double t_s, long step);

// t rounded to the nanosecond (the value written for a frame's time).
double frame_time(double t_s);

}  // namespace animat::render
