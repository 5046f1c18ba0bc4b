#include "render/frame_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

namespace animat::render {

namespace {

double deg(double rad) {
  const double d = std::fmod(rad * 180.0 / std::numbers::pi, 360.0);
  return d < 0 ? d + 360.0 : d;
}

nlohmann::json deg_or_null(const std::optional<double>& rad) { return rad ? nlohmann::json(deg(*rad)) : nlohmann::json(nullptr); }

nlohmann::json loop_json(const LoopView& v) {
  nlohmann::json j;
  j["channels"] = v.channels();
  j["salience"] = v.salience;
  if (v.has_drive()) {
    j["drive"] = v.drive;
    std::vector<double> p;
    for (int k = 0; k < v.channels(); ++k) p.push_back(v.persistence(k));
    j["persistence"] = p;
  }
  for (int n = 0; n < kNuclei; ++n) j[kNucleusNames[n]] = v.nucleus[n];
  j["threshold"] = v.threshold;
  return j;
}


nlohmann::json animat_json(const FrameState& s, nlohmann::json& j) {
  const OverlayValues& o = s.overlay;
  nlohmann::json st;
  if (o.E) st["E"] = *o.E;
  if (o.Ep) st["E_P"] = *o.Ep;
  if (o.D) st["D"] = *o.D;
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [name, v] : o.motivations) m[name] = v;
  st["motivations"] = m;
  j["state"] = st;
  const AnimatPose& a = s.animat;
  nlohmann::json pose{{"x_m", a.position_m.x}, {"y_m", a.position_m.y}, {"heading_deg", deg(a.heading_rad)}};
  if (a.estimated_position_m) {
    pose["estimated_x_m"] = a.estimated_position_m->x;
    pose["estimated_y_m"] = a.estimated_position_m->y;
  }
  j["pose"] = pose;
  j["reflex"] = a.reflex;
  nlohmann::json h{{"plan_deg", deg_or_null(s.map.planned_direction_rad)},
                   {"ventral_deg", deg_or_null(s.ventral.heading_rad)},
                   {"motor_deg", deg_or_null(o.heading_rad)}};
  if (!o.heading_rad) h["stand_reason"] = o.stand_reason;
  return h;
}

}  // namespace

double frame_time(double t_s) { return std::isfinite(t_s) ? std::round(t_s * 1e9) / 1e9 : t_s; }

std::string frame_json(const FrameState& s, long frame, double t_s, long step) {
  nlohmann::json j;
  j["frame"] = frame;
  j["t_s"] = frame_time(t_s);
  j["step"] = step;
  j["title"] = s.overlay.title;
  j["speed"] = s.overlay.speed_factor;
  j["caption"] = s.caption;
  j["act"] = s.overlay.selected_act.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.overlay.selected_act);
  if (s.animat.present) j["headings"] = animat_json(s, j);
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
    v["heading_deg"] = deg_or_null(s.ventral.heading_rad);
    if (!s.ventral.terms.empty()) {
      nlohmann::json t = nlohmann::json::object();
      for (const auto& [name, values] : s.ventral.terms) t[name] = values;
      v["terms"] = std::move(t);
    }
    j["ventral"] = std::move(v);
  }
  return j.dump(1) + "\n";
}

}  // namespace animat::render
