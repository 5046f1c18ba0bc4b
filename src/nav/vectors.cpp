// Topological navigation, vectors: Expl (local novelty, frontiers, random walk), BKA, and the
// fusion of the P(res) vectors into Plan (MODEL.md §3; design note in navigation.hpp).
#include "nav/navigation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "nav/internal.hpp"

namespace animat::nav {

using namespace detail;

namespace {

// The node with the least finite path length among those `wanted`; -1 if none (the first of
// equals).
template <class Wanted>
int nearest_on_paths(const std::vector<double>& dist, Wanted wanted) {
  int best = -1;
  for (int g = 0; g < static_cast<int>(dist.size()); ++g)
    if (wanted(g) && dist[static_cast<std::size_t>(g)] < kInf &&
        (best < 0 || dist[static_cast<std::size_t>(g)] < dist[static_cast<std::size_t>(best)]))
      best = g;
  return best;
}

// cos and sin of every sector's direction k * kSectorRad, computed once by the same calls as
// per use before (the same bits).
struct SectorTrig {
  std::array<double, kCameraSectors> c{}, s{};
  SectorTrig() {
    for (std::size_t k = 0; k < kCameraSectors; ++k) {
      const double dir = static_cast<double>(k) * kSectorRad;
      c[k] = std::cos(dir), s[k] = std::sin(dir);
    }
  }
};
const SectorTrig kSectorTrig;

}  // namespace

// ---- Navigation vectors -----------------------------------------------------------------------

void Navigation::random_walk(const Perception& in, double dt_s, Vec36& out, double height, double blocked_m) {
  std::normal_distribution<double> step(0.0, params_.random_walk_sigma_rad_per_sqrt_s * std::sqrt(dt_s));
  rw_heading_rad_ = wrap_neg_pi(rw_heading_rad_ + step(rng_));
  if (sonar_at(in, rw_heading_rad_) < blocked_m) {
    std::vector<double> free_dirs;
    for (int k = 0; k < kCameraSectors; ++k)
      if (sonar_at(in, k * kSectorRad) >= 2.0 * blocked_m) free_dirs.push_back(k * kSectorRad);
    if (!free_dirs.empty()) {
      std::uniform_int_distribution<std::size_t> pick(0, free_dirs.size() - 1);
      rw_heading_rad_ = wrap_neg_pi(free_dirs[pick(rng_)]);
    }
  }
  out.fill(0.0);
  add_bump(out, rw_heading_rad_, height);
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
  if (params_.route_block_after_s > 0.0) watch_routes(x, y, sonar, dt_s);
  bka_vector(x, y, sonar);
  if (params_.expl_visited_m > 0.0) map_.visited_mut().mark(x, y, params_.expl_visited_m);
  expl_vector(in, dt_s, x, y, sonar);
}

// Paths from the anchor, for BKA and the frontiers: computed only when one of them needs it.
void Navigation::paths_from_anchor() {
  if (anchor_field_node_ != anchor_) {
    dijkstra(anchor_, dist_, prev_);
    anchor_field_node_ = anchor_;
  }
}

// BKA: toward the nearest known node, unless already in a known place.
void Navigation::bka_vector(double x, double y, const SonarView& sonar) {
  out_.bka.fill(0.0);
  if (known(anchor_)) return;
  paths_from_anchor();
  const int best = nearest_on_paths(dist_, [&](int g) { return known(g); });
  bool ok = false;
  if (best >= 0) {
    const double dir = goal_direction(best, dist_, prev_, x, y, sonar, ok);
    if (ok) add_bump(out_.bka, dir, 1.0, bka_bump_);
  }
}

// What point_novelty reads of the parameters, copied once per local_novelty: read from the
// members at every point, they were loaded again after each call (the compiler cannot tell the
// calls leave them unchanged).
struct Navigation::NoveltyRule {
  bool visited;      // expl_visited_m > 0: the visited grid's marked points are mapped
  bool one_scan;     // min and full allow nearest_d2's one scan (else any_within, nearest_distance)
  double min, full;  // expl_novel_min_m, expl_novel_full_m
  double r2;         // min * min
  explicit NoveltyRule(const NavParams& p)
      : visited(p.expl_visited_m > 0.0), min(p.expl_novel_min_m), full(p.expl_novel_full_m), r2(min * min) {
    one_scan = min >= 0.0 && full > min && full * full > r2;
  }
};

// One sample point's novelty: 0 within expl_novel_min_m of a node or, with expl_visited_m, where
// the estimate has been; 1 beyond expl_novel_full_m. `near`: the position of the node found
// nearest this sample point before (on the current geometry; NaN: none), tried first.
inline double Navigation::point_novelty(const NoveltyRule& rule, double x_m, double y_m,
                                        std::array<double, 2>& near) const {
  if (rule.visited && map_.visited().marked(x_m, y_m)) return 0.0;  // been there
  double dn = 0.0;
  if (rule.one_scan) {
    // Mapped (any_within(x, y, min)) when `near` or the nearest node within `full` (a scan that
    // reaches every node within `min`) is within `min`; else that node's distance.
    const double dx = near[0] - x_m, dy = near[1] - y_m;
    if (dx * dx + dy * dy <= rule.r2) return 0.0;
    const double d2 = map_.nearest_d2(x_m, y_m, rule.full, near);
    if (d2 <= rule.r2) return 0.0;
    dn = std::sqrt(d2);
  } else {
    if (map_.any_within(x_m, y_m, rule.min)) return 0.0;  // mapped
    dn = map_.nearest_distance(x_m, y_m, rule.full);
  }
  return std::clamp((dn - rule.min) / (rule.full - rule.min), 0.0, 1.0);
}

Navigation::NoveltyPoints& Navigation::novelty_points_at(double x_m, double y_m) const {
  NoveltyPoints& p = novelty_points_;
  const uint64_t geometry = map_.geometry_version(), visited = map_.visited().version();
  if (p.x_m == x_m && p.y_m == y_m && p.geometry == geometry && p.visited == visited) return p;
  if (p.value.empty()) {  // the points of local_novelty's loop, r from expl_step_m to expl_range_m
    for (double r = params_.expl_step_m; r <= params_.expl_range_m; r += params_.expl_step_m) ++p.per_dir;
    p.value.resize(kCameraSectors * p.per_dir);
    p.near.resize(p.value.size());
  }
  if (p.near_geometry != geometry) {  // nodes moved or were added: the positions are stale
    p.near_geometry = geometry;
    std::fill(p.near.begin(), p.near.end(), std::array{kNaN, kNaN});
  }
  p.x_m = x_m, p.y_m = y_m, p.geometry = geometry, p.visited = visited;
  p.known.fill(0);
  return p;
}

// Local novelty along each direction, up to the obstacle the sonars see: per direction, the
// most novel sample point (point_novelty; the points are kept in novelty_points_ while the
// estimate, the map's geometry and the visited grid stay as they were).
// free_m: the sonars' free range along each direction. Direction kept_k (the kept focus, or -1)
// looks expl_keep_reach_margin_m further, and with expl_keep_free_memory_s as far as remembered.
Vec36 Navigation::local_novelty(double x, double y, const Vec36& free_m, int kept_k) const {
  Vec36 raw{};
  NoveltyPoints& points = novelty_points_at(x, y);
  const NoveltyRule rule(params_);
  for (std::size_t k = 0; k < kCameraSectors; ++k) {
    const bool kept = static_cast<int>(k) == kept_k;
    const double margin = kept ? params_.expl_keep_reach_margin_m : 0.0;
    const bool remembered = kept && params_.expl_keep_free_memory_s > 0.0 &&
                            t_s_ - free_mem_since_s_ >= params_.expl_keep_free_after_s;
    const double free = remembered ? std::max(free_m[k], free_mem_m_[k]) : free_m[k];
    const double reach = std::min(params_.expl_range_m, free - params_.expl_clearance_m + margin);
    const double c = kSectorTrig.c[k], s = kSectorTrig.s[k];
    double best = 0.0;
    double* value = points.value.data() + k * points.per_dir;  // r <= reach <= expl_range_m
    std::size_t& known = points.known[k];
    std::array<double, 2>* near = points.near.data() + k * points.per_dir;
    std::size_t i = 0;
    for (double r = params_.expl_step_m; r <= reach && best < 1.0; r += params_.expl_step_m, ++i) {
      if (i == known) value[i] = point_novelty(rule, x + r * c, y + r * s, near[i]), ++known;  // not kept yet
      best = std::max(best, value[i]);  // best >= 0: a point of novelty 0 leaves it as it was
    }
    raw[k] = best;
  }
  return raw;
}

void Navigation::remember_free(const Vec36& free_m, double x_m, double y_m) {
  const bool moved = std::hypot(x_m - free_mem_x_m_, y_m - free_mem_y_m_) > params_.expl_keep_free_radius_m;
  if (moved) free_mem_x_m_ = x_m, free_mem_y_m_ = y_m, free_mem_since_s_ = t_s_;
  for (std::size_t k = 0; k < kCameraSectors; ++k) {
    const double r = free_m[k];
    if (moved || r >= free_mem_m_[k] || t_s_ - free_mem_t_s_[k] > params_.expl_keep_free_memory_s)
      free_mem_m_[k] = r, free_mem_t_s_[k] = t_s_;
  }
}

// Among the directions at least half as novel as the most novel one, the best novelty less
// expl_focus_turn_cost per pi radians away from the previous exploration direction.
int Navigation::focus_channel(const Vec36& raw, double raw_max) const {
  int best_k = -1;
  double best_score = -1e300;
  for (int k = 0; k < kCameraSectors; ++k) {
    const double v = raw[static_cast<std::size_t>(k)];
    if (v < 0.5 * raw_max) continue;
    const double turn = std::abs(wrap_neg_pi(k * kSectorRad - expl_dir_rad_)) / kPi;
    const double score = v - params_.expl_focus_turn_cost * turn;
    if (score > best_score) best_score = score, best_k = k;
  }
  return best_k;
}

// Expl: the local novelty (focused on one direction, or spread); without it, toward the nearest
// frontier node; without one, a random walk.
void Navigation::expl_vector(const Perception& in, double dt_s, double x, double y, const SonarView& sonar) {
  const int prev_k = static_cast<int>(std::lround(expl_dir_rad_ / kSectorRad)) % kCameraSectors;
  const bool may_keep = params_.expl_focus && params_.expl_focus_keep && expl_dir_valid_;
  const Vec36 free_m = sonar.at_sectors();  // the sonars' free range along each direction, read once for both uses
  if (params_.expl_keep_free_memory_s > 0.0) remember_free(free_m, x, y);
  const Vec36 raw = local_novelty(x, y, free_m, may_keep ? prev_k : -1);
  const double raw_max = *std::max_element(raw.begin(), raw.end());
  out_.expl.fill(0.0);
  // Hysteresis of the focus: a kept direction stays while its novelty is at least
  // expl_local_keep_min (below expl_local_min): the sonar-capped reach changes as the body turns,
  // and with one threshold the drive flipped between the local direction and a frontier behind
  // the animat every few seconds (exp1: 110 and -56 deg, the animat turning on the spot).
  // The kept direction also looks expl_keep_reach_margin_m beyond the sonar-capped reach: with
  // the sonars' +-0.10 m noise a novel point at the edge of the reach came and went at every
  // read, the drive flipped between it and a frontier on the other side, and an exp1 animat
  // turned +-0.5 deg per tick on the spot for 1000 s until it died (README, "No trap").
  const bool keep = may_keep &&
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
    const int best_k = keep ? prev_k : focus_channel(raw, raw_max);
    expl_dir_rad_ = best_k * kSectorRad;
    expl_dir_valid_ = true;
    add_bump(out_.expl, expl_dir_rad_, 1.0, expl_bump_);  // a direction to take: full height (see above)
    return;
  }
  if (raw_max >= params_.expl_local_min) {
    const int w = params_.expl_spread_channels;
    for (int k = 0; k < kCameraSectors; ++k) {
      double& e = out_.expl[static_cast<std::size_t>(k)];
      int src = ((k - w) % kCameraSectors + kCameraSectors) % kCameraSectors;  // (k + j) mod 36, from j = -w
      for (int j = -w; j <= w; ++j, src = src + 1 == kCameraSectors ? 0 : src + 1)
        e = std::max(e, raw[static_cast<std::size_t>(src)] * (1.0 - std::abs(j) / static_cast<double>(w + 1)));
    }
    return;
  }
  // No local novelty: the anchor is no frontier any more; head for the nearest frontier node.
  expl_dir_valid_ = false;  // a new local focus is chosen afresh
  map_.nodes_mut()[static_cast<std::size_t>(anchor_)].frontier = false;
  const auto& nodes = map_.nodes();
  int best = -1;  // no frontier (a map explored to its walls): no paths to search
  if (std::any_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.frontier; })) {
    paths_from_anchor();
    best = nearest_on_paths(dist_, [&](int g) { return nodes[static_cast<std::size_t>(g)].frontier; });
  }
  if (best >= 0) {
    bool ok = false;
    const double dir = goal_direction(best, dist_, prev_, x, y, sonar, ok);
    if (ok) {
      add_bump(out_.expl, dir, params_.expl_frontier_height, expl_bump_);
      return;
    }
  }
  random_walk(in, dt_s, out_.expl, params_.expl_random_height_mapped, params_.random_walk_blocked_mapped_m);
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
