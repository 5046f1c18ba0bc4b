#include "render/sim_frame.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "render/bg_frame.hpp"
#include "render/world_frame.hpp"

namespace animat::render {

SimFrameBuilder::SimFrameBuilder(double trail_s, double history_s, double sample_s, double timeline_s, double timeline_sample_s)
    : trail_s_(trail_s), history_s_(history_s), sample_s_(sample_s), timeline_s_(timeline_s), timeline_sample_s_(timeline_sample_s) {}

void SimFrameBuilder::observe_timeline(const sim::Simulation& sim) {
  const sim::SimState& s = sim.state();
  const auto& dorsal = s.bg.dorsal.y[bg::EP];
  const auto& ventral = s.bg.ventral.y[bg::EP];
  dorsal_channels_ = static_cast<int>(dorsal.size());
  ventral_channels_ = static_cast<int>(ventral.size());
  const double td = sim.bg_preset().readout.dorsal_threshold, tv = s.ventral_threshold;
  auto margin = [](double y, double t) { return static_cast<float>(t > 0 ? (t - y) / t : -1.0); };
  const std::size_t n = static_cast<std::size_t>(dorsal.size() + ventral.size());
  if (column_.size() != n) column_.assign(n, -1e9f);
  for (Eigen::Index k = 0; k < dorsal.size(); ++k) column_[k] = std::max(column_[k], margin(dorsal[k], td));
  for (Eigen::Index k = 0; k < ventral.size(); ++k)
    column_[dorsal.size() + k] = std::max(column_[dorsal.size() + k], margin(ventral[k], tv));
  if (s.t_s + 1e-9 < next_column_s_) return;
  next_column_s_ = s.t_s + timeline_sample_s_;
  columns_.push_back(std::move(column_));
  column_.assign(n, -1e9f);
  const std::size_t keep = static_cast<std::size_t>(std::lround(timeline_s_ / timeline_sample_s_));
  while (columns_.size() > keep) columns_.pop_front();
}

void SimFrameBuilder::observe(const sim::Simulation& sim) {
  const sim::SimState& s = sim.state();
  if (!captions_ready_) captions_ = CaptionTrack(sim.scene().captions), captions_ready_ = true;
  captions_.observe(s.events);
  observe_timeline(sim);
  const auto& start = sim.scene().start;
  if (s.t_s + 1e-9 < next_sample_s_) return;
  next_sample_s_ = s.t_s + sample_s_;
  truth_.push_back({s.t_s, {s.pose.x_m, s.pose.y_m}});
  estimate_.push_back({s.t_s, {start.x_m + s.nav.x_m, start.y_m + s.nav.y_m}});
  while (!truth_.empty() && truth_.front().t_s < s.t_s - trail_s_) truth_.pop_front();
  while (!estimate_.empty() && estimate_.front().t_s < s.t_s - trail_s_) estimate_.pop_front();
  e_.push_back(static_cast<float>(s.internal.energy));
  ep_.push_back(static_cast<float>(s.internal.potential_energy));
  d_.push_back(static_cast<float>(s.internal.disorientation));
  const std::size_t keep = static_cast<std::size_t>(history_s_ / sample_s_);
  while (e_.size() > keep) e_.pop_front(), ep_.pop_front(), d_.pop_front();
}

FrameState SimFrameBuilder::frame(const sim::Simulation& sim, double speed_factor) const {
  const sim::SimState& s = sim.state();
  FrameState f = world_frame(sim.world());
  fill_perception(f, s.perception, sim.scene().sensors.sonar_range_m);
  f.animat.reflex = s.reflex;
  f.animat.estimated_position_m = Vec2{sim.scene().start.x_m + s.nav.x_m, sim.scene().start.y_m + s.nav.y_m};
  f.true_trajectory.assign(truth_.begin(), truth_.end());
  f.estimated_trajectory.assign(estimate_.begin(), estimate_.end());

  // Topological map, moved from the map frame (start position, compass axes) to the world.
  const auto& start = sim.scene().start;
  const auto& nodes = sim.navigation().map().nodes();
  const auto& prob = sim.navigation().probabilities();
  double pmax = 0;
  for (double p : prob) pmax = std::max(pmax, p);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    MapNode n;
    n.p_m = {start.x_m + nodes[i].x_m, start.y_m + nodes[i].y_m};
    n.probability = i < prob.size() && pmax > 0 ? prob[i] / pmax : 0.0;
    for (int r = 0; r < kResourceTypes; ++r) n.association[r] = nodes[i].assoc[r];
    f.map.nodes.push_back(n);
  }
  for (const auto& l : sim.navigation().map().links()) f.map.links.push_back({l.a, l.b});
  // Planned direction: the strongest direction of Plan, if any.
  const auto best = std::max_element(s.plan.begin(), s.plan.end());
  if (*best > 0.05) f.map.planned_direction_rad = (best - s.plan.begin()) * 2.0 * kPi / s.plan.size();

  const auto& ro = sim.bg_preset().readout;
  f.dorsal = dorsal_view(s.bg.dorsal, s.dorsal_salience, ro.dorsal_threshold, {"ReloadE", "ReloadE_P"});
  f.ventral = ventral_view(s.bg.ventral, s.ventral_salience, s.ventral_threshold);
  f.dorsal.drive.assign(s.dorsal_external.data(), s.dorsal_external.data() + s.dorsal_external.size());
  f.ventral.drive.assign(s.ventral_external.data(), s.ventral_external.data() + s.ventral_external.size());
  const control::VentralTerms terms = sim.ventral_terms();
  for (int k = 0; k < control::VentralTerms::kCount; ++k)
    f.ventral.terms.push_back({control::VentralTerms::kNames[k], {terms.term[k].begin(), terms.term[k].end()}});
  f.timeline.span_s = timeline_s_;
  f.timeline.sample_s = timeline_sample_s_;
  f.timeline.dorsal_channels = dorsal_channels_;
  f.timeline.ventral_channels = ventral_channels_;
  f.timeline.rows.assign(columns_.begin(), columns_.end());

  OverlayValues& o = f.overlay;
  o.title = sim.scene().name + "  seed " + std::to_string(sim.params().run.seed) + "  condition " +
            (sim.params().run.condition == sim::Condition::A ? "A" : "B");
  o.t_s = s.t_s;
  o.E = s.internal.energy;
  o.Ep = s.internal.potential_energy;
  o.D = s.internal.disorientation;
  o.motivations = {{"m(E)", s.motivations.e}, {"m(E_P)", s.motivations.ep}, {"m(BKA) = D", s.motivations.bka}};
  if (s.motivations.da > 0) o.motivations.push_back({"m(DA) = F", s.motivations.da});
  o.selected_act = s.dorsal_act == control::kReloadE ? "ReloadE" : s.dorsal_act == control::kReloadEp ? "ReloadE_P" : "";
  if (s.motor.translate) o.heading_rad = s.motor.heading_rad;
  // Why the animat does not translate, as the tick decided it: the reflex turning it, no
  // ventral channel disinhibited, a reload the stand rule holds it for (an act selected out of
  // reach does not), or a heading too far off the body's to drive toward (it turns in place).
  if (s.reflex) o.stand_reason = "reflex turning";
  else if (!s.bg_heading_rad) o.stand_reason = "no channel disinhibited";
  else if (sim::stands_for_act(s, sim.params().model.stand)) o.stand_reason = "reloading";
  else o.stand_reason = "turning in place";
  o.speed_factor = speed_factor;
  o.E_history.assign(e_.begin(), e_.end());
  o.Ep_history.assign(ep_.begin(), ep_.end());
  o.D_history.assign(d_.begin(), d_.end());
  o.history_span_s = e_.size() > 1 ? static_cast<double>(e_.size() - 1) * sample_s_ : 0.0;
  f.caption = captions_ready_ ? captions_.text_at(s.t_s) : world::caption_at(sim.scene().captions, s.t_s);
  f.caption_band = !sim.scene().captions.empty();
  return f;
}

}  // namespace animat::render
