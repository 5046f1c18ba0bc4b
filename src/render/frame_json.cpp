#include "render/frame_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace animat::render {

namespace {

double deg(double rad) {
  const double d = std::fmod(rad * 180.0 / std::numbers::pi, 360.0);
  return d < 0 ? d + 360.0 : d;
}

nlohmann::json loop_json(const LoopView& v) {
  nlohmann::json j;
  j["channels"] = v.channels();
  j["salience"] = v.salience;
  for (int n = 0; n < kNuclei; ++n) j[kNucleusNames[n]] = v.nucleus[n];
  j["threshold"] = v.threshold;
  return j;
}

}  // namespace

std::string frame_json(const FrameState& s, long frame, double t_s, long step) {
  nlohmann::json j;
  j["frame"] = frame;
  j["t_s"] = t_s;
  j["step"] = step;
  j["caption"] = s.caption;
  if (s.dorsal.channels() > 0) {
    nlohmann::json d = loop_json(s.dorsal);
    if (!s.dorsal.channel_names.empty()) d["names"] = s.dorsal.channel_names;
    d["selected"] = s.dorsal.selected;
    j["dorsal"] = std::move(d);
  }
  if (s.ventral.channels() > 0) {
    nlohmann::json v = loop_json(s.ventral);
    v["channel0_deg"] = deg(s.ventral.channel0_rad);
    std::vector<double> dis;
    for (double y : s.ventral.ep()) dis.push_back(std::max(0.0, s.ventral.threshold - y));
    v["disinhibition"] = dis;
    v["heading_deg"] = s.ventral.heading_rad ? nlohmann::json(deg(*s.ventral.heading_rad)) : nlohmann::json(nullptr);
    j["ventral"] = std::move(v);
  }
  return j.dump(1) + "\n";
}

}  // namespace animat::render
