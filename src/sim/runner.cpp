#include "sim/runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/traps.hpp"

namespace animat::sim {

namespace {
constexpr double kFlushPeriodS = 1.0;  // wall time between flushes of the partial files
double wall_now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
const char* act_label(int a) { return a == control::kReloadE ? "ReloadE" : a == control::kReloadEp ? "ReloadEp" : "none"; }
}  // namespace

Recorder::Recorder(const std::string& dir, double sample_s, bool channels)
    : dir_(dir), sample_s_(sample_s), next_sample_s_(sample_s), last_flush_s_(wall_now_s()), channels_(channels) {
  std::error_code ec;
  for (std::filesystem::path p = dir; !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    created_.insert(created_.begin(), p.string());
    if (p == p.parent_path()) break;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir, "cannot create the output directory" + (ec ? ": " + ec.message() : std::string()));
  trace_ = std::make_unique<AtomicFile>(dir + "/trace.csv");
  events_ = std::make_unique<AtomicFile>(dir + "/events.csv");
  buf_ = "t,x_m,y_m,heading_deg,est_x_m,est_y_m,E,Ep,D,m_E,m_Ep,m_BKA,m_DA,dorsal_act,heading_cmd_deg,map_nodes,reflex";
  if (channels_) {
    for (int k = 0; k < control::kDorsalChannels; ++k) buf_ += ",dorsal.ep." + std::to_string(k);
    for (int k = 0; k < control::kVentralChannels; ++k) buf_ += ",ventral.ep." + std::to_string(k);
    for (int k = 0; k < control::kDorsalChannels; ++k) buf_ += ",dorsal.s." + std::to_string(k);
    for (int k = 0; k < control::kVentralChannels; ++k) buf_ += ",ventral.s." + std::to_string(k);
  }
  buf_ += '\n';
  ebuf_ = "t,event,detail\n";
}

Recorder::~Recorder() {
  if (finished_) return;
  trace_.reset();  // removes the .partial files
  events_.reset();
  std::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) std::filesystem::remove(*it, ec);  // only if empty
}

void Recorder::write_out() {
  trace_->write(buf_);
  events_->write(ebuf_);
  buf_.clear();
  ebuf_.clear();
}

void Recorder::row(const Simulation& sim) {
  const SimState& s = sim.state();
  const auto& start = sim.scene().start;
  auto num = [&](double v) {
    buf_ += ',';
    append_double(buf_, v);
  };
  append_double(buf_, s.t_s);
  num(s.pose.x_m);
  num(s.pose.y_m);
  num(rad_to_deg(s.pose.heading_rad));
  num(start.x_m + s.nav.x_m);
  num(start.y_m + s.nav.y_m);
  num(s.internal.energy);
  num(s.internal.potential_energy);
  num(s.internal.disorientation);
  num(s.motivations.e);
  num(s.motivations.ep);
  num(s.motivations.bka);
  num(s.motivations.da);
  buf_ += ',';
  buf_ += act_label(s.dorsal_act);
  buf_ += ',';
  if (s.motor.translate) append_double(buf_, rad_to_deg(s.motor.heading_rad));
  buf_ += ',' + std::to_string(s.nav.node_count) + (s.reflex ? ",1" : ",0");
  if (channels_) {
    for (int k = 0; k < control::kDorsalChannels; ++k) num(s.bg.dorsal.y[bg::EP][k]);
    for (int k = 0; k < control::kVentralChannels; ++k) num(s.bg.ventral.y[bg::EP][k]);
    for (int k = 0; k < control::kDorsalChannels; ++k) num(s.dorsal_salience[k]);
    for (int k = 0; k < control::kVentralChannels; ++k) num(s.ventral_salience[k]);
  }
  buf_ += '\n';
}

void Recorder::record(const Simulation& sim) {
  const SimState& s = sim.state();
  for (const auto& e : s.events) {
    append_double(ebuf_, e.t_s);
    ebuf_ += ',';
    ebuf_ += event_name(e.kind);
    ebuf_ += ',' + e.detail + '\n';
  }
  if (s.t_s + 1e-9 >= next_sample_s_) {
    row(sim);
    next_sample_s_ += sample_s_;
    if (next_sample_s_ <= s.t_s) next_sample_s_ = s.t_s + sample_s_;  // sample < tick
  }
  if (buf_.size() > (1u << 20) || ebuf_.size() > (1u << 16)) write_out();
  // A clock read every 16 ticks; only whole rows ever reach the files.
  if (s.tick % 16 == 0 && wall_now_s() - last_flush_s_ >= kFlushPeriodS) {
    write_out();
    last_flush_s_ = wall_now_s();
  }
}

void Recorder::finish(const RunSummary& summary) {
  write_out();
  AtomicFile js(dir_ + "/summary.json");
  js.write(summary_json(summary));
  trace_->commit();
  events_->commit();
  js.commit();
  finished_ = true;
}

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scene"] = s.scene;
  j["seed"] = s.seed;
  j["condition"] = s.condition;
  j["survival_s"] = s.survival_s;
  j["end_cause"] = end_cause_name(s.cause);
  j["first_reload_resource"] = s.first_reload_resource.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s.first_reload_resource);
  if (!s.reload_ep_resource.empty()) j["reload_ep_resource"] = s.reload_ep_resource;
  j["distance_m"] = s.distance_m;
  j["stuck_s"] = s.stuck_s;
  j["reflex_s"] = s.reflex_s;
  j["map_nodes"] = s.map_nodes;
  j["blocked_links"] = s.blocked_links;
  j["ticks"] = s.ticks;
  j["wall_s"] = s.wall_s;
  j["sim_to_wall"] = s.sim_to_wall;
  if (!s.error.empty()) j["error"] = s.error;
  return j.dump(2) + "\n";
}

void add_end_state(const SimState& s, RunSummary& out) {
  out.survival_s = s.t_s;
  out.first_reload_resource = s.first_reload_resource;
  out.distance_m = s.distance_m;
  out.ticks = s.tick;
  out.map_nodes = s.nav.node_count;
  out.blocked_links = s.nav.blocked_links;
}

RunSummary run_to_end(Simulation& sim, const StopRule& rule, Recorder* rec, const std::atomic<bool>* interrupt,
                      const std::function<void(const Simulation&)>& on_tick) {
  RunSummary out;
  out.scene = sim.scene().name;
  out.seed = sim.params().run.seed;
  out.condition.assign(1, sim.params().run.condition == Condition::A ? 'A' : 'B');
  const auto t0 = std::chrono::steady_clock::now();
  const double tick = sim.params().run.tick_s;
  TrapMeter traps;
  while (true) {
    if (interrupt && interrupt->load(std::memory_order_relaxed)) {
      out.cause = EndCause::Interrupted;
      break;
    }
    if (sim.state().t_s + 0.5 * tick >= rule.max_duration_s) {
      out.cause = EndCause::MaxDuration;
      break;
    }
    try {
      sim.tick();
    } catch (const NonFiniteState& e) {
      out.cause = EndCause::NonFinite;
      out.error = e.what();
      break;
    }
    traps.observe(sim.state(), tick);
    if (rec) rec->record(sim);
    if (on_tick) on_tick(sim);
    const SimState& s = sim.state();
    if (s.dead) {
      out.cause = EndCause::Death;
      break;
    }
    // The paper stops a test "when the animat activates the ReloadE_P action" and counts, for
    // every test, the resource it reloaded at. Our dorsal readout can execute ReloadE_P a metre
    // or so before the resource is in reach (the 0.2 mProx(E_P) m(E_P) term); such an act has
    // no effect and, with the `usable` stand rule, the animat walks on. So the test stops at the
    // first ReloadE_P executed with an E_P resource in reach (rule.stop_needs_usable, default);
    // false stops at any activation and records "none" when no E_P is in reach.
    if (rule.stop_on_reload_ep && s.dorsal_act == control::kReloadEp) {
      const int u = sim.world().usable_resource(ResourceType::Ep);
      if (u >= 0 || !rule.stop_needs_usable) {
        out.cause = EndCause::ReloadEp;
        static const std::string kNone = "none";  // a literal here trips GCC 12's -Wrestrict
        out.reload_ep_resource = u >= 0 ? sim.world().resources()[u].spec.label : kNone;
        break;
      }
    }
  }
  add_end_state(sim.state(), out);
  out.stuck_s = traps.stuck_s();
  out.reflex_s = traps.reflex_s();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.sim_to_wall = out.wall_s > 0 ? out.survival_s / out.wall_s : 0.0;
  return out;
}

}  // namespace animat::sim
