// Topological navigation: localisation, map growth, D, resource memory, planning, Expl, BKA.
// Design note (every choice and its parameter) in navigation.hpp; matching and file format in
// map.hpp. Sections: helpers | construction | update | localisation | growth | D | memory |
// planning | vectors | fusion.
#include "nav/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "core/angles.hpp"

namespace animat::nav {

namespace {
constexpr double kSectorRad = kTwoPi / kCameraSectors;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Current sonar range interpolated at allocentric direction dir (sonar k at heading + k 45 deg).
double sonar_at(const Perception& in, double dir_rad) { return SonarView{in.sonar_m, in.compass_heading_rad}.at(dir_rad); }

}  // namespace

// ---- Construction -----------------------------------------------------------------------------

Navigation::Navigation(const NavParams& params, uint64_t seed) : params_(params), rng_(seed) {
  std::uniform_real_distribution<double> u(-kPi, kPi);
  rw_heading_rad_ = u(rng_);
}

void Navigation::refresh_link_lengths() const {
  // Path lengths use the relaxed node positions, not only the link's raw displacement: a wrong
  // loop closure (a short displacement between far-apart nodes) must not become a shortcut.
  const auto& links = map_.links();
  link_len_.resize(links.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    const Link& l = links[k];
    const Node& a = map_.nodes()[static_cast<std::size_t>(l.a)];
    const Node& b = map_.nodes()[static_cast<std::size_t>(l.b)];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    link_len_[k] = std::sqrt(std::max(l.dx_m * l.dx_m + l.dy_m * l.dy_m, dx * dx + dy * dy));
  }
}

bool Navigation::known(int i) const {
  return t_s_ - map_.nodes()[static_cast<std::size_t>(i)].created_s >= params_.known_age_s;
}

void Navigation::set_map(TopoMap m) {
  map_ = std::move(m);
  for (Node& n : map_.nodes_mut()) n.created_s = -kInf;
  post_.assign(static_cast<std::size_t>(map_.size()), map_.size() ? 1.0 / map_.size() : 0.0);
  p0_.clear();
  anchor_ = -1;
  off_x_ = off_y_ = 0.0;
  lost_ = map_.size() > 0;
  d_ = 0.0;
  frontier_cursor_ = 0;
  expl_dir_valid_ = false;
  ++version_;
}

void Navigation::load_map(const std::string& path) { set_map(TopoMap::load(path)); }

void Navigation::reset_pose(double x_m, double y_m, double sigma_m) {
  if (map_.size() == 0) return;
  p0_.clear();
  int best = -1;
  double best2 = kInf;
  const double s2 = std::max(sigma_m, 1e-3) * std::max(sigma_m, 1e-3);
  for (int i = 0; i < map_.size(); ++i) {
    const Node& n = map_.nodes()[static_cast<std::size_t>(i)];
    const double d2 = (n.x_m - x_m) * (n.x_m - x_m) + (n.y_m - y_m) * (n.y_m - y_m);
    if (d2 < best2) best2 = d2, best = i;
    if (d2 <= 9.0 * s2) p0_.push_back({i, std::exp(-0.5 * d2 / s2)});
  }
  if (p0_.empty()) p0_.push_back({best, 1.0});
  std::sort(p0_.begin(), p0_.end(), [](const Hyp& a, const Hyp& b) { return a.p > b.p; });
  if (static_cast<int>(p0_.size()) > params_.max_hypotheses) p0_.resize(static_cast<std::size_t>(params_.max_hypotheses));
  anchor_ = best;
  const Node& a = map_.nodes()[static_cast<std::size_t>(best)];
  off_x_ = x_m - a.x_m, off_y_ = y_m - a.y_m;
  lost_ = false;
}

// ---- Update -----------------------------------------------------------------------------------

const NavOutput& Navigation::update(const Perception& in) {
  const double dt = started_ ? std::max(0.0, in.t_s - t_prev_s_) : 0.0;
  started_ = true;
  t_prev_s_ = in.t_s;
  t_s_ = in.t_s;
  const double dx = in.odometry_distance_m * std::cos(in.compass_heading_rad);
  const double dy = in.odometry_distance_m * std::sin(in.compass_heading_rad);
  odo_x_ += dx, odo_y_ += dy;
  out_.created = false;
  if (!params_.use_map) {
    update_no_map(in, dt);
    return out_;
  }
  off_x_ += dx, off_y_ += dy;
  const int nodes_before = map_.size();
  const std::size_t links_before = map_.links().size();
  if (map_.size() == 0) {  // the very first node: the start pose is the map's origin
    Node n;
    n.gray = in.camera_gray;
    n.sonar_m = in.sonar_m;
    n.sonar_heading_rad = in.compass_heading_rad;
    n.x_m = off_x_, n.y_m = off_y_;
    n.created_s = in.t_s;
    anchor_ = map_.add_node(n);
    off_x_ = off_y_ = 0.0;
    p0_ = {{anchor_, 1.0}};
    post_ = {1.0};
    out_.created = true;
  } else {
    localise(in);
    maybe_create(in);
    check_lost(in, dt);
  }
  bool changed = map_.relax(params_);
  changed = (map_.size() != nodes_before || map_.links().size() != links_before) || changed;
  update_d(in, dt);
  changed = update_memory(in, dt) || changed;
  if (changed) ++version_;
  refresh_frontiers();
  compute_vectors(in, dt);
  return out_;
}

void Navigation::update_no_map(const Perception& in, double dt_s) {
  out_ = NavOutput{};
  out_.odo_x_m = odo_x_, out_.odo_y_m = odo_y_;
  out_.x_m = odo_x_, out_.y_m = odo_y_;
  random_walk(in, dt_s, out_.expl);
}

// ---- Localisation -----------------------------------------------------------------------------

void Navigation::localise(const Perception& in) {
  const auto n = static_cast<std::size_t>(map_.size());
  scratch_.assign(n, 0.0);
  const double off = std::hypot(off_x_, off_y_);
  if (lost_) {
    std::fill(scratch_.begin(), scratch_.end(), 1.0 / static_cast<double>(n));
  } else {
    const double s = params_.predict_sigma_base_m + params_.predict_sigma_per_m * off;
    const double inv2s2 = 0.5 / (s * s);
    double sum = 0.0;
    for (const Hyp& h : p0_) {
      const Node& a = map_.nodes()[static_cast<std::size_t>(h.node)];
      map_.for_each_within(a.x_m + off_x_, a.y_m + off_y_, 3.0 * s, [&](int j, double d2) {
        const double v = h.p * std::exp(-d2 * inv2s2);
        scratch_[static_cast<std::size_t>(j)] += v;
        sum += v;
      });
    }
    const double fl = params_.predict_floor / static_cast<double>(n);
    if (sum > 0.0) {
      const double k = (1.0 - params_.predict_floor) / sum;
      for (double& v : scratch_) v = v * k + fl;
    } else {
      std::fill(scratch_.begin(), scratch_.end(), 1.0 / static_cast<double>(n));
    }
  }
  post_.resize(n);
  double sum = 0.0;
  // Nodes that only hold the floor's mass cannot become the best one (their posterior is at
  // most floor / N); they get the likelihood's upper bound 1 instead of a match computation.
  // When lost, every node is matched.
  const double floor_mass = params_.predict_floor / static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    double l = 1.0;
    if (lost_ || scratch_[j] > 2.0 * floor_mass)
      l = map_.match(params_, static_cast<int>(j), in.camera_gray, in.sonar_m, in.compass_heading_rad).likelihood;
    post_[j] = scratch_[j] * (params_.outlier_likelihood + (1.0 - params_.outlier_likelihood) * l);
    sum += post_[j];
  }
  if (sum > 1e-300) {
    for (double& v : post_) v /= sum;
  } else {
    post_ = scratch_;  // the perception fits no node at all: keep the prediction
  }
  const int best = static_cast<int>(std::max_element(post_.begin(), post_.end()) - post_.begin());

  auto rebuild_p0 = [&] {
    p0_.clear();
    const double pmax = post_[static_cast<std::size_t>(best)];
    for (std::size_t j = 0; j < n; ++j)
      if (post_[j] >= params_.prune_relative * pmax) p0_.push_back({static_cast<int>(j), post_[j]});
    std::sort(p0_.begin(), p0_.end(), [](const Hyp& a, const Hyp& b) { return a.p > b.p; });
    if (static_cast<int>(p0_.size()) > params_.max_hypotheses) p0_.resize(static_cast<std::size_t>(params_.max_hypotheses));
  };

  if (lost_) {
    anchor_ = best;
    off_x_ = off_y_ = 0.0;
    lost_ = false;
    rebuild_p0();
    return;
  }
  if (best == anchor_) return;
  const Node& a = map_.nodes()[static_cast<std::size_t>(anchor_)];
  const Node& b = map_.nodes()[static_cast<std::size_t>(best)];
  const double rx = a.x_m + off_x_ - b.x_m, ry = a.y_m + off_y_ - b.y_m, r = std::hypot(rx, ry);
  // The perception pulls the estimate toward the new best node by a fraction (a complementary
  // filter: odometry for the short term, the map against drift); a residual beyond
  // closure_residual_m is a perceptual re-localisation (loop closure).
  if (r > params_.closure_residual_m) {
    const double pb = post_[static_cast<std::size_t>(best)], pa = post_[static_cast<std::size_t>(anchor_)];
    if (pb < params_.closure_min_prob || pb < params_.closure_ratio * pa) return;
    const double nx = rx * (1.0 - params_.anchor_pull), ny = ry * (1.0 - params_.anchor_pull);
    // The link records what the odometry measured, but the planner walks links: a closure
    // between nodes on either side of a wall (the old anchor was a wrong estimate) became a path
    // through the wall, and the animat pushed against it toward a resource behind (measured in
    // exp1). With closure_link_checked, the link is made only under the dense-link test.
    if (!params_.closure_link_checked || reachable_between(anchor_, best))
      map_.add_link(anchor_, best, off_x_ - nx, off_y_ - ny);
    off_x_ = nx, off_y_ = ny;
    ++closures_;
  } else {
    const double lx = b.x_m - a.x_m, ly = b.y_m - a.y_m, len = std::hypot(lx, ly);
    if (len <= params_.link_switch_max_m && (!params_.links_checked || reachable_between(anchor_, best)))
      map_.add_link(anchor_, best, lx, ly);
    // The change of best node says the animat is crossing the perceptual boundary between the
    // two nodes: pull the estimate along their axis toward their midpoint. (Pulling toward the
    // new node instead would push the estimate forward at every change: a bias.)
    double ex = 0.0, ey = 0.0;
    if (len > 1e-9) {
      const double ux = lx / len, uy = ly / len;
      const double mx = 0.5 * (a.x_m + b.x_m) - (a.x_m + off_x_), my = 0.5 * (a.y_m + b.y_m) - (a.y_m + off_y_);
      const double e = params_.anchor_pull * (mx * ux + my * uy);
      ex = e * ux, ey = e * uy;
    }
    off_x_ = rx + ex, off_y_ = ry + ey;
  }
  anchor_ = best;
  rebuild_p0();
}

// A sustained mismatch between the perception and the most probable node means the estimate
// left the animat behind: re-localise globally at the next update. The correction alone cannot
// do it, since nodes outside the prediction's support hold only the floor's mass: an exp1
// animat pressed against the thin upper cross wall for 1,700 s, estimated 0.35 m beyond it in
// the top room and planning from there (it did not move, so the prediction never widened).
void Navigation::check_lost(const Perception& in, double dt_s) {
  if (params_.lost_after_s <= 0.0 || out_.created || dt_s <= 0.0) return;
  const double q = map_.match(params_, anchor_, in.camera_gray, in.sonar_m, in.compass_heading_rad).q;
  mismatch_s_ = q > params_.lost_q_min ? mismatch_s_ + dt_s : 0.0;
  if (mismatch_s_ < params_.lost_after_s) return;
  mismatch_s_ = 0.0;
  lost_ = true;
}

// ---- Map growth -------------------------------------------------------------------------------

bool Navigation::reachable_between(int i, int j) const {
  const Node& a = map_.nodes()[static_cast<std::size_t>(i)];
  const Node& b = map_.nodes()[static_cast<std::size_t>(j)];
  const double dist = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m), dir = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  if (dist > params_.link_radius_m) return false;
  auto free_m = [&](int k, double d) {
    const SonarView v = map_.node_sonar(k);
    return params_.link_sonar_chord ? v.chord_at(d) : v.at(d);
  };
  if (free_m(i, dir) < dist + params_.link_free_margin_m) return false;
  return free_m(j, dir + kPi) >= dist + params_.link_free_margin_m;
}

void Navigation::maybe_create(const Perception& in) {
  const Node& a = map_.nodes()[static_cast<std::size_t>(anchor_)];
  const double x = a.x_m + off_x_, y = a.y_m + off_y_;
  if (map_.any_within(x, y, params_.node_spacing_m)) return;
  bool matched = false;
  map_.for_each_within(x, y, params_.match_radius_m, [&](int j, double) {
    if (!matched && map_.match(params_, j, in.camera_gray, in.sonar_m, in.compass_heading_rad).q <= params_.match_q_max)
      matched = true;
  });
  if (matched) return;
  Node n;
  n.gray = in.camera_gray;
  n.sonar_m = in.sonar_m;
  n.sonar_heading_rad = in.compass_heading_rad;
  n.x_m = x, n.y_m = y;
  n.created_s = in.t_s;
  const int from = anchor_;
  const double ox = off_x_, oy = off_y_;
  const int id = map_.add_node(n);
  if (!params_.links_checked || reachable_between(from, id)) map_.add_link(from, id, ox, oy);
  // Dense links: to every node within link_radius_m that both nodes' sonars see as reachable.
  map_.for_each_within(x, y, params_.link_radius_m, [&](int j, double) {
    if (j == id || !reachable_between(j, id)) return;
    const Node& o = map_.nodes()[static_cast<std::size_t>(j)];
    map_.add_link(j, id, x - o.x_m, y - o.y_m);
  });
  map_.nodes_mut()[static_cast<std::size_t>(id)].frontier = novel_direction_from_node(id);
  anchor_ = id;
  off_x_ = off_y_ = 0.0;
  p0_ = {{id, 1.0}};
  post_.assign(static_cast<std::size_t>(map_.size()), 0.0);
  post_[static_cast<std::size_t>(id)] = 1.0;
  d_ += (1.0 - d_) * params_.d_rise_per_node;
  out_.created = true;
}

// ---- Disorientation ---------------------------------------------------------------------------

void Navigation::update_d(const Perception& in, double dt_s) {
  if (out_.created || dt_s <= 0.0) return;
  if (!known(anchor_)) return;
  if (map_.match(params_, anchor_, in.camera_gray, in.sonar_m, in.compass_heading_rad).q > params_.match_q_max) return;
  d_ *= std::exp(-dt_s / params_.d_fall_tau_s);
}

// ---- Resource memory --------------------------------------------------------------------------

bool Navigation::update_memory(const Perception& in, double dt_s) {
  if (dt_s <= 0.0) return false;
  const double pmax = *std::max_element(post_.begin(), post_.end());
  if (pmax <= 0.0) return false;
  bool changed = false;
  auto& nodes = map_.nodes_mut();
  const Node& anchor = nodes[static_cast<std::size_t>(anchor_)];
  const double ex = anchor.x_m + off_x_, ey = anchor.y_m + off_y_;
  auto learn = [&](int j) {
    const double a = post_[static_cast<std::size_t>(j)] / pmax;
    if (a < params_.hebb_active_min) return;
    Node& n = nodes[static_cast<std::size_t>(j)];
    // A goal is a place where the resource is usable: with hebb_learn_radius_m, only the nodes
    // near the estimate learn (forgetting stays with every active node).
    const bool here = params_.hebb_learn_radius_m <= 0.0 || std::hypot(n.x_m - ex, n.y_m - ey) <= params_.hebb_learn_radius_m;
    for (int r = 0; r < kResourceTypes; ++r) {
      const auto ri = static_cast<std::size_t>(r);
      const double before = n.assoc[ri];
      if (in.usable[ri]) {
        if (!here) continue;
        n.assoc[ri] = 1.0 - (1.0 - n.assoc[ri]) * std::exp(-params_.hebb_learn_rate_per_s * a * dt_s);
      } else if (in.mprox[ri] < params_.hebb_absent_mprox_max && n.assoc[ri] > 0.0) {
        n.assoc[ri] *= std::exp(-params_.hebb_forget_rate_per_s * a * dt_s);
      }
      changed = changed || std::abs(n.assoc[ri] - before) > 1e-9;
    }
  };
  // Active nodes are among the propagated hypotheses (or the new node).
  if (out_.created) {
    learn(anchor_);
  } else {
    for (int j = 0; j < map_.size(); ++j)
      if (post_[static_cast<std::size_t>(j)] >= params_.hebb_active_min * pmax) learn(j);
  }
  return changed;
}

// ---- Frontiers --------------------------------------------------------------------------------

bool Navigation::novel_direction_from_node(int i) const {
  const Node& n = map_.nodes()[static_cast<std::size_t>(i)];
  constexpr int kDirs = 12;
  for (int k = 0; k < kDirs; ++k) {
    const double dir = k * kTwoPi / kDirs;
    const double reach = std::min(params_.expl_range_m, map_.node_sonar(i).at(dir) - params_.expl_clearance_m);
    const double c = std::cos(dir), s = std::sin(dir);
    for (double r = params_.expl_step_m; r <= reach; r += params_.expl_step_m)
      if (!map_.any_within(n.x_m + r * c, n.y_m + r * s, params_.expl_novel_full_m)) return true;
  }
  return false;
}

void Navigation::refresh_frontiers() {
  const auto n = static_cast<std::size_t>(map_.size());
  if (n == 0) return;
  for (int k = 0; k < params_.frontier_refresh_per_update && k < static_cast<int>(n); ++k) {
    frontier_cursor_ %= n;
    const int i = static_cast<int>(frontier_cursor_++);
    if (map_.nodes()[static_cast<std::size_t>(i)].frontier)  // only frontiers can stop being one
      map_.nodes_mut()[static_cast<std::size_t>(i)].frontier = novel_direction_from_node(i);
  }
}

// ---- Planning ---------------------------------------------------------------------------------

void Navigation::dijkstra(int source, std::vector<double>& dist, std::vector<int>& prev) const {
  const auto n = static_cast<std::size_t>(map_.size());
  dist.assign(n, kInf);
  prev.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[static_cast<std::size_t>(source)] = 0.0;
  q.push({0.0, source});
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    for (const auto& [v, l] : map_.adjacent(u)) {
      const double nd = d + link_len_[static_cast<std::size_t>(l)];
      if (nd < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = nd;
        prev[static_cast<std::size_t>(v)] = u;
        q.push({nd, v});
      }
    }
  }
}

double Navigation::goal_direction(int goal, const std::vector<double>&, const std::vector<int>& prev, double x_m,
                                  double y_m, const SonarView& sonar, bool& ok) const {
  path_.clear();
  for (int cur = goal; cur >= 0; cur = prev[static_cast<std::size_t>(cur)]) path_.push_back(cur);
  std::reverse(path_.begin(), path_.end());  // source .. goal
  const double dir = pull_string(path_, x_m, y_m, sonar);
  ok = !std::isnan(dir);
  return dir;
}

void Navigation::add_bump(Vec36& v, double dir_rad, double height) const {
  const double inv2s2 = 0.5 / (params_.plan_bump_sigma_rad * params_.plan_bump_sigma_rad);
  for (std::size_t k = 0; k < kCameraSectors; ++k) {
    const double dth = wrap_neg_pi(static_cast<double>(k) * kSectorRad - dir_rad);
    v[k] = std::max(v[k], height * std::exp(-dth * dth * inv2s2));
  }
}

std::array<Vec36, kResourceTypes> Navigation::planner_from(int node, double x_m, double y_m) const {
  if (node < 0 || node >= map_.size()) return {};
  const Node& n = map_.nodes()[static_cast<std::size_t>(node)];
  return planner_from(node, x_m, y_m, SonarView{n.sonar_m, n.sonar_heading_rad});
}

std::array<Vec36, kResourceTypes> Navigation::planner_from(int node, double x_m, double y_m, const SonarView& sonar) const {
  return planner_from(node, x_m, y_m, sonar, PlanContext{});
}

void Navigation::ensure_plan_cache() const {
  if (cache_version_ == version_) return;
  refresh_link_lengths();
  for (std::size_t r = 0; r < kResourceTypes; ++r) {
    // Goal places: the associated nodes grouped by single linkage within plan_place_radius_m
    // (one place per resource of the type, as far as the map tells them apart); one goal field
    // per place, so P(res) has a bump toward every known place, not only the nearest one.
    const auto n = static_cast<std::size_t>(map_.size());
    std::vector<int> place(n, -1);
    int places = 0;
    auto goal = [&](std::size_t i) { return map_.nodes()[i].assoc[r] >= params_.plan_min_weight; };
    auto near = [&](std::size_t a, std::size_t b) {
      const Node& u = map_.nodes()[a];
      const Node& v = map_.nodes()[b];
      return !params_.plan_per_place || std::hypot(v.x_m - u.x_m, v.y_m - u.y_m) <= params_.plan_place_radius_m;
    };
    for (std::size_t g = 0; g < n; ++g) {
      if (!goal(g) || place[g] >= 0) continue;
      const int id = places++;
      std::vector<std::size_t> stack{g};
      place[g] = id;
      while (!stack.empty()) {
        const std::size_t u = stack.back();
        stack.pop_back();
        for (std::size_t v = 0; v < n; ++v)
          if (place[v] < 0 && goal(v) && near(u, v)) place[v] = id, stack.push_back(v);
      }
    }
    fields_c_[r].assign(static_cast<std::size_t>(places), {});
    for (int c = 0; c < places; ++c) goal_field(r, place, c, fields_c_[r][static_cast<std::size_t>(c)]);
  }
  cache_version_ = version_;
  anchor_field_node_ = -1;
}

void Navigation::goal_field(std::size_t r, const std::vector<int>& place, int which, GoalField& f) const {
  std::vector<double>& phi = f.phi;
  std::vector<int>& next = f.next;
  f.goals.clear();
  // Multi-source Dijkstra from the goal nodes, each starting at -decay ln(w): then
  // exp(-phi_j / decay) = max_g w_g exp(-path(j, g) / decay); next_j is the neighbour of j on
  // its best path toward a goal.
  const auto n = static_cast<std::size_t>(map_.size());
  phi.assign(n, kInf);
  next.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (std::size_t g = 0; g < n; ++g) {
    const double w = map_.nodes()[g].assoc[r];
    if (w < params_.plan_min_weight || place[g] != which) continue;
    f.goals.push_back(static_cast<int>(g));
    phi[g] = -params_.plan_decay_m * std::log(w);
    q.push({phi[g], static_cast<int>(g)});
  }
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (d > phi[static_cast<std::size_t>(u)]) continue;
    for (const auto& [v, l] : map_.adjacent(u)) {
      const double nd = d + link_len_[static_cast<std::size_t>(l)];
      if (nd < phi[static_cast<std::size_t>(v)]) {
        phi[static_cast<std::size_t>(v)] = nd;
        next[static_cast<std::size_t>(v)] = u;
        q.push({nd, v});
      }
    }
  }
}

double Navigation::pull_string(const std::vector<int>& path, double x_m, double y_m, const SonarView& sonar,
                               int* aim) const {
  // Aim at the farthest path node (path[0] is the start, at most plan_lookahead_m along the
  // path) whose straight line from the animat stays in mapped space (every point within
  // plan_corridor_m of some node: nodes are free places) and which the sonars see free that far
  // (a thin wall between nodes). The first path node beyond 0.05 m is the fallback.
  auto pos = [&](int i) {
    const Node& n = map_.nodes()[static_cast<std::size_t>(i)];
    return std::pair{n.x_m, n.y_m};
  };
  double along = 0.0;
  std::size_t last = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto [ax, ay] = pos(path[k - 1]);
    const auto [bx, by] = pos(path[k]);
    along += std::hypot(bx - ax, by - ay);
    if (along > params_.plan_lookahead_m) break;
    last = k;
  }
  // The previous aim (with `aim`): the path node aimed at last update. It is kept while it is
  // on the path within the lookahead, farther than plan_aim_reached_m, in mapped space and free
  // for the interpolated sonar without margin (a relaxed test), until a node farther along
  // passes the full test: the aim advances and does not flicker. Without it the sonar test
  // accepted whichever path node lay near a sonar beam, so the aim turned with the body: the
  // animat spun on the spot beside the exp1 pillar for 700 s, the bump 80 deg off its heading.
  std::size_t kept = path.size();
  if (aim && *aim >= 0)
    for (std::size_t k = 0; k <= last && k < path.size(); ++k)
      if (path[k] == *aim) kept = k;
  auto in_mapped_space = [&](double lx, double ly, double len) {
    for (double r = 0.25; r < len; r += 0.25)
      if (!map_.any_within(x_m + lx * r / len, y_m + ly * r / len, params_.plan_corridor_m)) return false;
    return true;
  };
  // With `aim`, nodes within plan_aim_reached_m are reached: aiming at the node the animat
  // stands on gives a direction that turns as it moves (the orbit of the issue).
  const double reached_m = aim ? std::max(0.05, params_.plan_aim_reached_m) : 0.05;
  for (std::size_t k = last + 1; k-- > 0;) {
    const auto [tx, ty] = pos(path[k]);
    const double lx = tx - x_m, ly = ty - y_m, len = std::hypot(lx, ly);
    if (len < reached_m) continue;
    const double dir = std::atan2(ly, lx);
    // Free for the target node's own stored sonars looking back at the animat (static: the
    // current sonars turn with the body, and the aim then turned with it), or for the current
    // sonars (the lesser of the two nearest with plan_sonar_min).
    const double free_m = params_.plan_visibility_from_target ? map_.node_sonar(path[k]).min_at(dir + kPi)
                          : params_.plan_sonar_min            ? sonar.min_at(dir)
                                                              : sonar.at(dir);
    bool ok = (free_m >= len + params_.link_free_margin_m || k == 0) && in_mapped_space(lx, ly, len);
    if (!ok && k == kept) ok = free_m >= len && in_mapped_space(lx, ly, len);  // relaxed
    if (ok || (k == 0 && !aim)) {
      if (aim) *aim = path[k];
      return std::atan2(ly, lx);
    }
  }
  // With `aim`, no node passed: the first path node beyond reach (the way the path leaves).
  for (std::size_t k = 0; aim && k < path.size(); ++k) {
    const auto [tx, ty] = pos(path[k]);
    if (std::hypot(tx - x_m, ty - y_m) < reached_m) continue;
    *aim = path[k];
    return std::atan2(ty - y_m, tx - x_m);
  }
  // Every path node is on top of the animat: head along the path's last segment.
  if (path.size() >= 2) {
    const auto [ax, ay] = pos(path[path.size() - 2]);
    const auto [bx, by] = pos(path.back());
    return std::atan2(by - ay, bx - ax);
  }
  return std::nan("");
}

std::array<Vec36, kResourceTypes> Navigation::planner_from(int node, double x_m, double y_m, const SonarView& sonar,
                                                           const PlanContext& ctx) const {
  std::array<Vec36, kResourceTypes> p{};
  if (node < 0 || node >= map_.size()) return p;
  ensure_plan_cache();
  for (std::size_t r = 0; r < kResourceTypes; ++r) {
  if (ctx.starts) (*ctx.starts)[r].resize(fields_c_[r].size(), -1);
  if (ctx.aims) (*ctx.aims)[r].resize(fields_c_[r].size(), -1);
  for (std::size_t c = 0; c < fields_c_[r].size(); ++c) {
    const GoalField& field = fields_c_[r][c];
    const std::vector<double>& phi_ = field.phi;
    const std::vector<int>& next_ = field.next;
    // Start: the node near the animat (seen by the sonars) with the shortest way to a goal.
    int start = -1, kept = -1;
    double here = kInf, kept_cost = kInf;
    const int prev_start = ctx.starts ? (*ctx.starts)[r][c] : -1;
    map_.for_each_within(x_m, y_m, params_.plan_here_radius_m, [&](int j, double d2) {
      const double f = phi_[static_cast<std::size_t>(j)];
      if (f == kInf) return;
      const double d = std::sqrt(d2);
      const Node& o = map_.nodes()[static_cast<std::size_t>(j)];
      if (d > 0.05 && sonar.at(std::atan2(o.y_m - y_m, o.x_m - x_m)) < d) return;  // behind an obstacle
      if (j == prev_start) kept = j, kept_cost = d + f;
      if (d + f < here) here = d + f, start = j;
    });
    // Two starts of nearly equal cost on two routes (around a pillar, either side of a node)
    // made the planned direction flip between them at every update under the sonar noise
    // (exp1: 160 and 290 deg on alternate ticks, the animat turning on the spot for 500 s).
    if (kept >= 0 && kept_cost <= here + params_.plan_start_keep_m) start = kept, here = kept_cost;
    if (ctx.starts) (*ctx.starts)[r][c] = start;
    if (start < 0) {
      if (phi_[static_cast<std::size_t>(node)] == kInf) continue;  // no goal of this type reachable
      start = node;
      const Node& a = map_.nodes()[static_cast<std::size_t>(node)];
      here = phi_[static_cast<std::size_t>(node)] + std::hypot(a.x_m - x_m, a.y_m - y_m);
    }
    path_.clear();
    for (int cur = start; cur >= 0 && path_.size() < static_cast<std::size_t>(map_.size()); cur = next_[static_cast<std::size_t>(cur)])
      path_.push_back(cur);
    int* aim = ctx.aims ? &(*ctx.aims)[r][c] : nullptr;
    const double dir = pull_string(path_, x_m, y_m, sonar, aim);
    if (std::isnan(dir)) continue;
    add_bump(p[r], dir, std::exp(-here / params_.plan_decay_m) * arrival_factor(field, x_m, y_m, r, ctx.seen_mprox));
  }
  }
  return p;
}

double Navigation::arrival_factor(const GoalField& field, double x_m, double y_m, std::size_t r,
                                  const std::array<double, kResourceTypes>* seen_mprox) const {
  // The last metre belongs to the taxon (Prox terms of the saliences): near its goal nodes a
  // planned bump points at a node the animat stands on, and under the turning law such a target
  // was circled for half an hour (exp1). So, while the resource is seen, the bump fades.
  if (!seen_mprox || params_.plan_arrive_m <= 0.0 || (*seen_mprox)[r] < params_.plan_arrive_mprox_min) return 1.0;
  double d = kInf;
  for (int g : field.goals) {
    const Node& n = map_.nodes()[static_cast<std::size_t>(g)];
    d = std::min(d, std::hypot(n.x_m - x_m, n.y_m - y_m));
  }
  return std::clamp(d / params_.plan_arrive_m, 0.0, 1.0);
}

// ---- Navigation vectors -----------------------------------------------------------------------

void Navigation::random_walk(const Perception& in, double dt_s, Vec36& out) {
  std::normal_distribution<double> step(0.0, params_.random_walk_sigma_rad_per_sqrt_s * std::sqrt(dt_s));
  rw_heading_rad_ = wrap_neg_pi(rw_heading_rad_ + step(rng_));
  if (sonar_at(in, rw_heading_rad_) < params_.random_walk_blocked_m) {
    std::vector<double> free_dirs;
    for (int k = 0; k < kCameraSectors; ++k)
      if (sonar_at(in, k * kSectorRad) >= 2.0 * params_.random_walk_blocked_m) free_dirs.push_back(k * kSectorRad);
    if (!free_dirs.empty()) {
      std::uniform_int_distribution<std::size_t> pick(0, free_dirs.size() - 1);
      rw_heading_rad_ = wrap_neg_pi(free_dirs[pick(rng_)]);
    }
  }
  out.fill(0.0);
  add_bump(out, rw_heading_rad_, params_.expl_random_height);
}

void Navigation::compute_vectors(const Perception& in, double dt_s) {
  const Node& a = map_.nodes()[static_cast<std::size_t>(anchor_)];
  const double x = a.x_m + off_x_, y = a.y_m + off_y_;
  out_.d = d_;
  out_.node = anchor_;
  out_.node_x_m = a.x_m, out_.node_y_m = a.y_m;
  out_.x_m = x, out_.y_m = y;
  out_.odo_x_m = odo_x_, out_.odo_y_m = odo_y_;
  out_.node_count = map_.size();
  out_.link_count = static_cast<int>(map_.links().size());
  out_.closures = closures_;

  const SonarView sonar{in.sonar_m, in.compass_heading_rad};
  out_.p = planner_from(anchor_, x, y, sonar, {&in.mprox, &plan_starts_, &plan_aims_});  // refreshes the cache if the map changed
  // Paths from the anchor, for BKA and the frontiers: computed only when one of them needs it.
  auto paths_from_anchor = [&] {
    if (anchor_field_node_ != anchor_) {
      dijkstra(anchor_, dist_, prev_);
      anchor_field_node_ = anchor_;
    }
  };

  // BKA: toward the nearest known node, unless already in a known place.
  out_.bka.fill(0.0);
  if (!known(anchor_)) {
    paths_from_anchor();
    int best = -1;
    for (int g = 0; g < map_.size(); ++g)
      if (known(g) && dist_[static_cast<std::size_t>(g)] < kInf &&
          (best < 0 || dist_[static_cast<std::size_t>(g)] < dist_[static_cast<std::size_t>(best)]))
        best = g;
    bool ok = false;
    if (best >= 0) {
      const double dir = goal_direction(best, dist_, prev_, x, y, sonar, ok);
      if (ok) add_bump(out_.bka, dir, 1.0);
    }
  }

  // Expl: local novelty along each direction, up to the obstacle the sonars see.
  Vec36 raw{};
  double raw_max = 0.0;
  const double span = params_.expl_novel_full_m - params_.expl_novel_min_m;
  for (std::size_t k = 0; k < kCameraSectors; ++k) {
    const double dir = static_cast<double>(k) * kSectorRad;
    const double reach = std::min(params_.expl_range_m, sonar.at(dir) - params_.expl_clearance_m);
    const double c = std::cos(dir), s = std::sin(dir);
    double best = 0.0;
    for (double r = params_.expl_step_m; r <= reach && best < 1.0; r += params_.expl_step_m) {
      if (map_.any_within(x + r * c, y + r * s, params_.expl_novel_min_m)) continue;  // mapped: novelty 0
      const double dn = map_.nearest_distance(x + r * c, y + r * s, params_.expl_novel_full_m);
      best = std::max(best, std::clamp((dn - params_.expl_novel_min_m) / span, 0.0, 1.0));
    }
    raw[k] = best;
    raw_max = std::max(raw_max, best);
  }
  out_.expl.fill(0.0);
  // Hysteresis of the focus: a kept direction stays while its novelty is at least
  // expl_local_keep_min (below expl_local_min): the sonar-capped reach changes as the body turns,
  // and with one threshold the drive flipped between the local direction and a frontier behind
  // the animat every few seconds (exp1: 110 and -56 deg, the animat turning on the spot).
  const int prev_k = static_cast<int>(std::lround(expl_dir_rad_ / kSectorRad)) % kCameraSectors;
  const bool keep = params_.expl_focus && params_.expl_focus_keep && expl_dir_valid_ &&
                    raw[static_cast<std::size_t>(prev_k)] >= std::min(params_.expl_local_min, params_.expl_local_keep_min);
  if (params_.expl_focus && (keep || raw_max >= params_.expl_local_min)) {
    // One direction, not a novelty landscape: the ventral GPR cannot select a broad, flat
    // profile (README, "Saturation of the ventral loop": a flat salience of 0.25 leaves every
    // EP/SNr output above the readout threshold). Among the directions at least half as novel
    // as the most novel one, the one nearest the previous exploration direction (turning costs
    // expl_focus_turn_cost per pi radians of novelty), so the animat commits to a way. The bump
    // has height 1: Expl enters the salience as 0.25 Expl, and anything much lower cannot
    // disinhibit a ventral channel at all.
    // Commitment (params_.expl_focus_keep): the previous direction is kept while it is still
    // novel. Re-choosing at every update let the choice flip between two novel directions while
    // the animat turned in place (the sonar-capped reach of each direction changes as the body
    // rotates), and at 10 deg/s it then turned back and forth for ever (measured in exp1).
    int best_k = -1;
    if (keep) best_k = prev_k;
    double best_score = -1e300;
    for (int k = 0; k < kCameraSectors && !keep; ++k) {
      const double v = raw[static_cast<std::size_t>(k)];
      if (v < 0.5 * raw_max) continue;
      const double turn = std::abs(wrap_neg_pi(k * kSectorRad - expl_dir_rad_)) / kPi;
      const double score = v - params_.expl_focus_turn_cost * turn;
      if (score > best_score) best_score = score, best_k = k;
    }
    expl_dir_rad_ = best_k * kSectorRad;
    expl_dir_valid_ = true;
    add_bump(out_.expl, expl_dir_rad_, 1.0);  // a direction to take: full height (see above)
    return;
  }
  if (raw_max >= params_.expl_local_min) {
    const int w = params_.expl_spread_channels;
    for (int k = 0; k < kCameraSectors; ++k)
      for (int j = -w; j <= w; ++j) {
        const int src = ((k + j) % kCameraSectors + kCameraSectors) % kCameraSectors;
        const double v = raw[static_cast<std::size_t>(src)] * (1.0 - std::abs(j) / static_cast<double>(w + 1));
        out_.expl[static_cast<std::size_t>(k)] = std::max(out_.expl[static_cast<std::size_t>(k)], v);
      }
    return;
  }
  // No local novelty: the anchor is no frontier any more; head for the nearest frontier node.
  expl_dir_valid_ = false;  // a new local focus is chosen afresh
  map_.nodes_mut()[static_cast<std::size_t>(anchor_)].frontier = false;
  paths_from_anchor();
  int best = -1;
  for (int g = 0; g < map_.size(); ++g)
    if (map_.nodes()[static_cast<std::size_t>(g)].frontier && dist_[static_cast<std::size_t>(g)] < kInf &&
        (best < 0 || dist_[static_cast<std::size_t>(g)] < dist_[static_cast<std::size_t>(best)]))
      best = g;
  if (best >= 0) {
    bool ok = false;
    const double dir = goal_direction(best, dist_, prev_, x, y, sonar, ok);
    if (ok) {
      add_bump(out_.expl, dir, params_.expl_frontier_height);
      return;
    }
  }
  random_walk(in, dt_s, out_.expl);
}

// ---- Plan fusion (MODEL.md §3) ----------------------------------------------------------------

Vec36 fuse_plan(const std::array<Vec36, kResourceTypes>& p, const PlanMotivations& m) {
  Vec36 out{};
  const auto e = static_cast<std::size_t>(ResourceType::E), ep = static_cast<std::size_t>(ResourceType::Ep),
             da = static_cast<std::size_t>(ResourceType::DA);
  for (std::size_t k = 0; k < kCameraSectors; ++k) {
    const double v = 1.0 - (1.0 - m.m_e * p[e][k]) * (1.0 - m.m_ep * p[ep][k]) - m.m_da * p[da][k];
    out[k] = std::clamp(v, 0.0, 1.0);
  }
  return out;
}

}  // namespace animat::nav
