// Topological navigation: update, localisation, map growth, D, resource memory, frontiers.
// Design note (every choice and its parameter) in navigation.hpp; matching and file format in
// map.hpp; planning in planner.cpp; the vectors Expl and BKA and the plan fusion in vectors.cpp.
#include "nav/navigation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/exp.hpp"
#include "nav/internal.hpp"

namespace animat::nav {

using namespace detail;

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
    if (link_dropped(k)) link_len_[k] = kInf;  // a route into a wall (planner.cpp)
  }
}

void Navigation::set_map(TopoMap m) {
  map_ = std::move(m);
  for (Node& n : map_.nodes_mut()) n.created_s = -kInf;
  post_.assign(static_cast<std::size_t>(map_.size()), map_.size() ? 1.0 / map_.size() : 0.0);
  p0_.clear();
  anchor_ = -1;
  off_x_ = off_y_ = 0.0;
  path_anchor_ = -1;
  lost_ = map_.size() > 0;
  d_ = 0.0;
  frontier_cursor_ = 0;
  frontier_dir_.clear();
  link_block_s_.clear();  // a new map's links: none dropped yet
  out_.blocked_links = 0;
  forget_caches();
  expl_dir_valid_ = false;
  ++version_;
  if (params_.map_start_sigma_m > 0.0 && map_.size() > 0)
    reset_pose(map_.nodes()[0].x_m, map_.nodes()[0].y_m, params_.map_start_sigma_m);
}

void Navigation::load_map(const std::string& path) { set_map(TopoMap::load(path)); }

void Navigation::forget_caches() {
  frontier_geometry_.clear();
  novelty_points_ = {};
  expl_bump_ = bka_bump_ = {};
  place_bumps_ = {};
  plan_inputs_.valid = false;
}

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
    if (d2 <= kKernelCutSigmas * kKernelCutSigmas * s2) p0_.push_back({i, std::exp(-0.5 * d2 / s2)});
  }
  if (p0_.empty()) p0_.push_back({best, 1.0});
  std::sort(p0_.begin(), p0_.end(), [](const Hyp& a, const Hyp& b) { return a.p > b.p; });
  if (static_cast<int>(p0_.size()) > params_.max_hypotheses) p0_.resize(static_cast<std::size_t>(params_.max_hypotheses));
  anchor_ = best;
  path_anchor_ = -1;  // a placed pose: no path travelled from the anchor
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
  if (anchor_ != path_anchor_) path_anchor_ = anchor_, path_m_ = 0.0;
  path_m_ += std::abs(in.odometry_distance_m);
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
  random_walk(in, dt_s, out_.expl, params_.expl_random_height, params_.random_walk_blocked_m);
}

// ---- Localisation -----------------------------------------------------------------------------

void Navigation::localise(const Perception& in) {
  predict();
  correct(in);
  const int best = static_cast<int>(std::max_element(post_.begin(), post_.end()) - post_.begin());
  if (lost_) {
    anchor_ = best;
    off_x_ = off_y_ = 0.0;
    lost_ = false;
    rebuild_p0(best);
    return;
  }
  if (best != anchor_) change_anchor(best);
}

// Prediction (design note): the anchor distribution moved by the offset, into scratch_.
void Navigation::predict() {
  const auto n = static_cast<std::size_t>(map_.size());
  scratch_.assign(n, 0.0);
  const double off = std::hypot(off_x_, off_y_);
  if (lost_) {
    lost_prior();
  } else {
    const double s = params_.predict_sigma_base_m + params_.predict_sigma_per_m * off;
    const double inv2s2 = 0.5 / (s * s);
    double sum = 0.0;
    double* pred = scratch_.data();  // locals: the exp call made the compiler reload members
    for (const Hyp& h : p0_) {
      const Node& a = map_.nodes()[static_cast<std::size_t>(h.node)];
      const double hp = h.p;
      map_.for_each_within(a.x_m + off_x_, a.y_m + off_y_, kKernelCutSigmas * s, [&](int j, double d2) {
        const double v = hp * exp_kernel(-d2 * inv2s2);
        pred[j] += v;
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
}

// Correction: the prediction times the perception's likelihood, into post_.
void Navigation::correct(const Perception& in) {
  const auto n = static_cast<std::size_t>(map_.size());
  post_.resize(n);
  double sum = 0.0;
  // Nodes that only hold the floor's mass cannot become the best one (their posterior is at
  // most floor / N); they get the likelihood's upper bound 1 instead of a match computation.
  // When lost, every node is matched.
  // The loop reads locals (the match call made the compiler reload every member each time).
  const double floor_mass = params_.predict_floor / static_cast<double>(n), bound = 2.0 * floor_mass;
  const double outlier = params_.outlier_likelihood, inlier = 1.0 - outlier;
  const double unmatched = outlier + inlier * 1.0;  // the factor of the likelihood's bound
  const bool lost = lost_;
  const double* pred = scratch_.data();
  double* post = post_.data();
  for (std::size_t j = 0; j < n; ++j) {
    double f = unmatched;
    if (lost || pred[j] > bound)
      f = outlier + inlier * map_.match(params_, static_cast<int>(j), in.camera_gray, in.sonar_m, in.compass_heading_rad).likelihood;
    post[j] = pred[j] * f;
    sum += post[j];
  }
  if (sum > 1e-300) {
    for (double& v : post_) v /= sum;
  } else {
    post_ = scratch_;  // the perception fits no node at all: keep the prediction
  }
}

// The anchor distribution p0 from the posterior: pruned relative to the best, at most
// max_hypotheses, most probable first.
void Navigation::rebuild_p0(int best) {
  p0_.clear();
  const double pmax = post_[static_cast<std::size_t>(best)];
  for (std::size_t j = 0; j < post_.size(); ++j)
    if (post_[j] >= params_.prune_relative * pmax) p0_.push_back({static_cast<int>(j), post_[j]});
  std::sort(p0_.begin(), p0_.end(), [](const Hyp& a, const Hyp& b) { return a.p > b.p; });
  if (static_cast<int>(p0_.size()) > params_.max_hypotheses) p0_.resize(static_cast<std::size_t>(params_.max_hypotheses));
}

// The most probable node changed to `best`: a loop closure or a pull toward the pair's midpoint
// (design note), then `best` is the anchor.
void Navigation::change_anchor(int best) {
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
  rebuild_p0(best);
}

// The prediction once lost: uniform over the nodes within lost_radius_m of the estimate (all
// nodes with 0, or when none is that near). A global search re-localised a T-maze animat standing
// at the end of one branch onto the other branch's end (two dead ends look alike), 5.7 m away
// after 460 s of a well-localised mapping run; the map it then built was a mirror image.
void Navigation::lost_prior() {
  const auto n = static_cast<std::size_t>(map_.size());
  std::fill(scratch_.begin(), scratch_.end(), 0.0);
  int near = 0;
  // A loaded map starts lost with no anchor (anchor_ = -1): that search is global.
  if (params_.lost_radius_m > 0.0 && anchor_ >= 0 && anchor_ < map_.size()) {
    const Node& a = map_.nodes()[static_cast<std::size_t>(anchor_)];
    map_.for_each_within(a.x_m + off_x_, a.y_m + off_y_, params_.lost_radius_m, [&](int j, double) {
      scratch_[static_cast<std::size_t>(j)] = 1.0;
      ++near;
    });
  }
  if (near == 0) std::fill(scratch_.begin(), scratch_.end(), 1.0);
  const double total = near == 0 ? static_cast<double>(n) : static_cast<double>(near);
  for (double& v : scratch_) v /= total;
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
  if (link_free_m(i, dir) < dist + params_.link_free_margin_m) return false;
  return link_free_m(j, dir + kPi) >= dist + params_.link_free_margin_m;
}

double Navigation::link_free_m(int k, double dir_rad) const {
  const SonarView v = map_.node_sonar(k);
  return params_.link_sonar_chord ? v.chord_at(dir_rad) : v.at(dir_rad);
}

// A new node no checked link joins is linked to its anchor if the animat came from there (the
// path since the anchor became the anchor within link_free_margin_m of the link's length) or
// either node's sonar sees the link free; else to the nearest node either sonar sees free
// (within 1.22 m, see below); else to none. An exp 1 animat died pushing at the upper cross wall along a
// link to an anchor across it: the anchor had been adopted 0.78 m away and 0.16 m of travel
// before (src/sim/README.md, "A new node's fallback link").
int Navigation::isolated_link_target(int from, int id) const {
  const Node& n = map_.nodes()[static_cast<std::size_t>(id)];
  auto seen_free = [&](int j) {
    const Node& o = map_.nodes()[static_cast<std::size_t>(j)];
    const double dist = std::hypot(o.x_m - n.x_m, o.y_m - n.y_m);
    const double dir = std::atan2(o.y_m - n.y_m, o.x_m - n.x_m), need = dist + params_.link_free_margin_m;
    return link_free_m(id, dir) >= need || link_free_m(j, dir + kPi) >= need;
  };
  const Node& a = map_.nodes()[static_cast<std::size_t>(from)];
  const double to_anchor = std::hypot(a.x_m - n.x_m, a.y_m - n.y_m);
  const double path = path_anchor_ == from ? path_m_ : 0.0;
  if (std::abs(path - to_anchor) <= params_.link_free_margin_m || seen_free(from)) return from;
  // for_each_within passes squared distances. The bound below compares them with link_radius_m
  // itself, so the search reaches sqrt(1.5) = 1.22 m, not 1.5 m: a slip found in review, kept
  // because every figure of session 16 was measured with it (src/sim/README.md).
  int best = -1;
  double best_d2 = params_.link_radius_m;
  map_.for_each_within(n.x_m, n.y_m, params_.link_radius_m, [&](int j, double d2) {
    if (j == id || j == from || d2 >= best_d2 || !seen_free(j)) return;
    best = j, best_d2 = d2;
  });
  return best;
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
  bool linked = !params_.links_checked || reachable_between(from, id);
  if (linked) map_.add_link(from, id, ox, oy);
  // Dense links: to every node within link_radius_m that both nodes' sonars see as reachable.
  map_.for_each_within(x, y, params_.link_radius_m, [&](int j, double) {
    if (j == id || !reachable_between(j, id)) return;
    const Node& o = map_.nodes()[static_cast<std::size_t>(j)];
    map_.add_link(j, id, x - o.x_m, y - o.y_m);
    linked = true;
  });
  // A node no test joined (a doorway or a corner between its beams and the anchor's) keeps the
  // way the animat came: of 224 maps of the tests (seeds 101-132) only 118 had every goal node
  // on a route from the start without it (src/sim/README.md, "No trap"). With
  // link_isolated_seen_free, only a node it came from or a sonar sees free (isolated_link_target).
  const int to = linked || !params_.link_isolated_to_anchor ? -1
                 : params_.link_isolated_seen_free      ? isolated_link_target(from, id)
                                                        : from;
  if (to == from) {
    map_.add_link(from, id, ox, oy);
  } else if (to >= 0) {
    const Node& o = map_.nodes()[static_cast<std::size_t>(to)];
    map_.add_link(to, id, x - o.x_m, y - o.y_m);
  }
  map_.nodes_mut()[static_cast<std::size_t>(id)].frontier = frontier_test(id);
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
  } else {  // the threshold and the posterior in locals: learn's stores made the loop reload them
    const double active = params_.hebb_active_min * pmax;
    const double* post = post_.data();
    for (int j = 0, n = map_.size(); j < n; ++j)
      if (post[j] >= active) learn(j);
  }
  return changed;
}

// ---- Frontiers --------------------------------------------------------------------------------

namespace {
// The frontier test's directions with their cos and sin, computed once by the same calls as per
// use before (the same bits).
struct FrontierDirs {
  std::array<double, kFrontierDirections> dir{}, c{}, s{};
  FrontierDirs() {
    for (int k = 0; k < kFrontierDirections; ++k) {
      const auto j = static_cast<std::size_t>(k);
      dir[j] = k * kTwoPi / kFrontierDirections;
      c[j] = std::cos(dir[j]), s[j] = std::sin(dir[j]);
    }
  }
};
const FrontierDirs kFrontierDirs;
}  // namespace

bool Navigation::novel_direction_from_node(int i) const {
  const Node& n = map_.nodes()[static_cast<std::size_t>(i)];
  const SonarView sonar = map_.node_sonar(i);
  // A point every expl_step_m along (c, s), up to the free range less the clearance (at most
  // expl_range_m), lies expl_novel_full_m from every node.
  auto novel_along = [&](double c, double s, double free_m) {
    const double reach = std::min(params_.expl_range_m, free_m - params_.expl_clearance_m);
    for (double r = params_.expl_step_m; r <= reach; r += params_.expl_step_m)
      if (!map_.any_within(n.x_m + r * c, n.y_m + r * s, params_.expl_novel_full_m)) return true;
    return false;
  };
  frontier_dir_.resize(static_cast<std::size_t>(map_.size()), 0);
  int& first = frontier_dir_[static_cast<std::size_t>(i)];
  for (int j = 0; j < kFrontierDirections; ++j) {
    const auto k = static_cast<std::size_t>((first + j) % kFrontierDirections);
    const double dir = kFrontierDirs.dir[k];
    const double free_m = params_.frontier_sonar_min ? sonar.min_at(dir) : sonar.at(dir);
    if (novel_along(kFrontierDirs.c[k], kFrontierDirs.s[k], free_m)) {
      first = static_cast<int>(k);
      return true;
    }
  }
  if (!params_.frontier_sonar_axes) return false;
  for (std::size_t b = 0; b < kSonars; ++b) {
    const double dir = sonar.heading_rad + static_cast<double>(b) * kTwoPi / kSonars;
    if (novel_along(std::cos(dir), std::sin(dir), sonar.range_m[b])) return true;
  }
  return false;
}

bool Navigation::frontier_test(int i) {
  const bool novel = novel_direction_from_node(i);
  frontier_geometry_.resize(static_cast<std::size_t>(map_.size()), kNoGeometry);
  frontier_geometry_[static_cast<std::size_t>(i)] = novel ? map_.geometry_version() : kNoGeometry;
  return novel;
}

void Navigation::refresh_frontiers() {
  const auto n = static_cast<std::size_t>(map_.size());
  if (n == 0) return;
  frontier_geometry_.resize(n, kNoGeometry);
  for (int k = 0; k < params_.frontier_refresh_per_update && k < static_cast<int>(n); ++k) {
    frontier_cursor_ %= n;
    const auto i = frontier_cursor_++;
    // Only frontiers can stop being one, and not on the geometry their last test ran on.
    if (map_.nodes()[i].frontier && frontier_geometry_[i] != map_.geometry_version())
      map_.nodes_mut()[i].frontier = frontier_test(static_cast<int>(i));
  }
}

}  // namespace animat::nav
