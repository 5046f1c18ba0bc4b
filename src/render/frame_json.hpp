// The JSON written beside each PNG frame: every channel's salience and nucleus outputs of both
// loops, the thresholds and the readouts, so one can step through disinhibition frame by frame.
//
//   {"frame": 12, "t_s": 0.012, "step": 12, "caption": "..." ("" when none),
//    "dorsal":  {"channels": 2, "names": [...], "salience": [...], "d1": [...], "d2": [...],
//                "stn": [...], "gp": [...], "ep": [...], "vl": [...], "trn": [...], "p": [...],
//                "threshold": 0.045, "selected": 0},
//    "ventral": {"channels": 36, "channel0_deg": 0, ..., "threshold": 0.26,
//                "disinhibition": [...], "heading_deg": 95.0 | null}}
// A loop that is absent (no channels) is left out.
#pragma once
#include <string>

#include "render/frame_state.hpp"

namespace animat::render {

std::string frame_json(const FrameState& s, long frame, double t_s, long step);

}  // namespace animat::render
