// Topological navigation, planning: Dijkstra over the map, goal places, P(res) by string pulling
// (design note in navigation.hpp, "Planning").
#include "nav/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/exp.hpp"
#include "nav/internal.hpp"

namespace animat::nav {

using namespace detail;

// ---- Planning ---------------------------------------------------------------------------------

void Navigation::dijkstra(int source, std::vector<double>& dist, std::vector<int>& prev) const {
  const std::pair<double, int> seed{0.0, source};
  shortest_paths({&seed, 1}, dist, prev);  // no allocation: this runs on the tick's paths
}

namespace {
// A binary min-heap of nodes by (dist, index), each node at most once, its place in `at` (-1:
// not in it), so that a shorter path raises a node in place (decrease-key).
struct NodeHeap {
  std::vector<int>& heap;
  std::vector<int>& at;
  const std::vector<double>& dist;
  bool before(int a, int b) const {
    const double da = dist[static_cast<std::size_t>(a)], db = dist[static_cast<std::size_t>(b)];
    return da < db || (!(db < da) && a < b);
  }
  void place(std::size_t i, int v) { heap[i] = v, at[static_cast<std::size_t>(v)] = static_cast<int>(i); }
  void up(std::size_t i) {
    const int v = heap[i];
    for (; i > 0 && before(v, heap[(i - 1) / 2]); i = (i - 1) / 2) place(i, heap[(i - 1) / 2]);
    place(i, v);
  }
  void down(std::size_t i) {
    const int v = heap[i];
    for (std::size_t c = 2 * i + 1; c < heap.size(); i = c, c = 2 * i + 1) {
      if (c + 1 < heap.size() && before(heap[c + 1], heap[c])) ++c;
      if (!before(heap[c], v)) break;
      place(i, heap[c]);
    }
    place(i, v);
  }
  void push_or_raise(int v) {  // after dist[v] was lowered
    const int i = at[static_cast<std::size_t>(v)];
    if (i >= 0) return up(static_cast<std::size_t>(i));
    heap.push_back(v);
    up(heap.size() - 1);
  }
  int pop() {
    const int u = heap.front();
    at[static_cast<std::size_t>(u)] = -1;
    const int last = heap.back();
    heap.pop_back();
    if (!heap.empty()) heap.front() = last, down(0);
    return u;
  }
};
}  // namespace

// Dijkstra over the links' lengths from every seed (cost, node) at once (distinct nodes): dist[v]
// is the least seed cost plus path length, prev[v] v's neighbour on that path (-1 at seeds and at
// nodes out of reach). Nodes are settled in increasing (dist, index) order, the order in which
// a std::priority_queue of (cost, node) entries, pushed at each shorter path, pops the current
// ones (a settled node's dist cannot fall again: the lengths are >= 0), so the results are its.
void Navigation::shortest_paths(std::span<const std::pair<double, int>> seeds, std::vector<double>& dist,
                                std::vector<int>& prev) const {
  const auto n = static_cast<std::size_t>(map_.size());
  dist.assign(n, kInf);
  prev.assign(n, -1);
  heap_.clear();
  heap_at_.assign(n, -1);
  NodeHeap q{heap_, heap_at_, dist};
  for (const auto& [cost, node] : seeds) {
    dist[static_cast<std::size_t>(node)] = cost;
    q.push_or_raise(node);
  }
  while (!heap_.empty()) {
    const int u = q.pop();
    const double d = dist[static_cast<std::size_t>(u)];
    for (const auto& [v, l] : map_.adjacent(u)) {
      const double nd = d + link_len_[static_cast<std::size_t>(l)];
      if (nd < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = nd;
        prev[static_cast<std::size_t>(v)] = u;
        q.push_or_raise(v);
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
  add_bump(v, dir_rad, height, params_.plan_bump_sigma_rad);
}

namespace {
// Sector k's value of a bump toward dir_rad: height exp(-d^2 inv2s2), d the wrapped angle.
double bump_value(std::size_t k, double dir_rad, double height, double inv2s2) {
  const double dth = wrap_neg_pi(static_cast<double>(k) * kSectorRad - dir_rad);
  return height * exp_kernel(-dth * dth * inv2s2);
}
}  // namespace

void Navigation::add_bump(Vec36& v, double dir_rad, double height, double sigma_rad) const {
  const double inv2s2 = 0.5 / (sigma_rad * sigma_rad);
  for (std::size_t k = 0; k < kCameraSectors; ++k) v[k] = std::max(v[k], bump_value(k, dir_rad, height, inv2s2));
}

void Navigation::add_bump(Vec36& v, double dir_rad, double height, KeptBump& kept) const {
  add_bump(v, dir_rad, height, params_.plan_bump_sigma_rad, kept);
}

// The same values as add_bump(v, dir_rad, height, sigma_rad), computed only when the key changes.
void Navigation::add_bump(Vec36& v, double dir_rad, double height, double sigma_rad, KeptBump& kept) const {
  if (!(kept.dir_rad == dir_rad && kept.height == height && kept.sigma_rad == sigma_rad)) {
    const double inv2s2 = 0.5 / (sigma_rad * sigma_rad);
    kept.dir_rad = dir_rad, kept.height = height, kept.sigma_rad = sigma_rad;
    for (std::size_t k = 0; k < kCameraSectors; ++k) kept.value[k] = bump_value(k, dir_rad, height, inv2s2);
  }
  for (std::size_t k = 0; k < kCameraSectors; ++k) v[k] = std::max(v[k], kept.value[k]);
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
  const bool graph = plan_graph_changed();
  if (graph) {
    refresh_link_lengths();
    anchor_field_node_ = -1;
  }
  for (std::size_t r = 0; r < kResourceTypes; ++r) {
    const bool assoc = plan_assoc_changed(r);  // records them whatever `graph` says
    if (graph || assoc) build_goal_fields(r);
  }
  plan_inputs_.valid = true;
  cache_version_ = version_;
}

// Whether the nodes' positions, the links or their drops differ from the last build's (or
// there was none since forget_caches); records them.
bool Navigation::plan_graph_changed() const {
  PlanInputs& in = plan_inputs_;
  const auto n = static_cast<std::size_t>(map_.size());
  bool changed = !in.valid || in.links != map_.links().size() || in.drops != link_drops_ || in.xy.size() != 2 * n;
  in.xy.resize(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Node& v = map_.nodes()[i];
    changed = changed || std::memcmp(&in.xy[2 * i], &v.x_m, sizeof(double)) != 0 ||
              std::memcmp(&in.xy[2 * i + 1], &v.y_m, sizeof(double)) != 0;
    in.xy[2 * i] = v.x_m, in.xy[2 * i + 1] = v.y_m;
  }
  in.links = map_.links().size(), in.drops = link_drops_;
  return changed;
}

// Whether type r's associations differ (bits) from those its fields were last built on; records them.
bool Navigation::plan_assoc_changed(std::size_t r) const {
  std::vector<double>& kept = plan_inputs_.assoc[r];
  const auto n = static_cast<std::size_t>(map_.size());
  bool changed = !plan_inputs_.valid || kept.size() != n;
  kept.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = map_.nodes()[i].assoc[r];
    changed = changed || std::memcmp(&kept[i], &w, sizeof(double)) != 0;
    kept[i] = w;
  }
  return changed;
}

// Goal places: type r's associated nodes grouped by single linkage within plan_place_radius_m
// (one place per resource of the type, as far as the map tells them apart); one goal field per
// place, so P(res) has a bump toward every known place, not only the nearest one.
void Navigation::build_goal_fields(std::size_t r) const {
  const auto n = static_cast<std::size_t>(map_.size());
  std::vector<int> place(n, -1);
  int places = 0;
  auto goal = [&](std::size_t i) { return map_.nodes()[i].assoc[r] >= params_.plan_min_weight; };
  auto near = [&](std::size_t a, std::size_t b) {
    const Node& u = map_.nodes()[a];
    const Node& v = map_.nodes()[b];
    return !params_.plan_per_place || std::hypot(v.x_m - u.x_m, v.y_m - u.y_m) <= params_.plan_place_radius_m;
  };
  std::vector<std::size_t> goals;  // in index order: the scans below meet them as a scan of every node did
  for (std::size_t i = 0; i < n; ++i)
    if (goal(i)) goals.push_back(i);
  for (std::size_t g : goals) {
    if (place[g] >= 0) continue;
    const int id = places++;
    std::vector<std::size_t> stack{g};
    place[g] = id;
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      for (std::size_t v : goals)
        if (place[v] < 0 && near(u, v)) place[v] = id, stack.push_back(v);
    }
  }
  fields_c_[r].resize(static_cast<std::size_t>(places));  // goal_field sets every member (vectors kept)
  for (int c = 0; c < places; ++c) goal_field(r, place, c, fields_c_[r][static_cast<std::size_t>(c)]);
}

void Navigation::goal_field(std::size_t r, const std::vector<int>& place, int which, GoalField& f) const {
  f.goals.clear();
  // Multi-source Dijkstra from the goal nodes, each starting at -decay ln(w): then
  // exp(-phi_j / decay) = max_g w_g exp(-path(j, g) / decay); next_j is the neighbour of j on
  // its best path toward a goal.
  std::vector<std::pair<double, int>> seeds;
  for (std::size_t g = 0; g < static_cast<std::size_t>(map_.size()); ++g) {
    const double w = map_.nodes()[g].assoc[r];
    if (w < params_.plan_min_weight || place[g] != which) continue;
    f.goals.push_back(static_cast<int>(g));
    seeds.push_back({-params_.plan_decay_m * std::log(w), static_cast<int>(g)});
  }
  shortest_paths(seeds, f.phi, f.next);
  double w_sum = 0.0;
  f.cx_m = f.cy_m = 0.0;
  for (int g : f.goals) {
    const Node& n = map_.nodes()[static_cast<std::size_t>(g)];
    f.cx_m += n.assoc[r] * n.x_m, f.cy_m += n.assoc[r] * n.y_m, w_sum += n.assoc[r];
  }
  if (w_sum > 0.0) f.cx_m /= w_sum, f.cy_m /= w_sum;
}

double Navigation::pull_string(const std::vector<int>& path, double x_m, double y_m, const SonarView& sonar,
                               int* aim) const {
  // Aim at the farthest path node (path[0] is the start, at most plan_lookahead_m along the
  // path) whose straight line from the animat stays in mapped space (every point within
  // plan_corridor_m of some node: nodes are free places) and which the sonars see free that far
  // (a thin wall between nodes). The first path node not passed (below) is the fallback.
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
  // Passed nodes (plan_skip_passed): path[k] is behind once the animat is nearer the next path
  // node than path[k] is. The aim is never one of them: when every node ahead failed the tests
  // below, the fallback was path[0], a kept start node the animat had walked past, and the bump
  // pointed back the way it came (the T-maze: 260 deg for 0.75 s in the stem, long enough for the
  // other branch's bump to win the ventral loop and its persistence to hold it).
  std::size_t first = 0;
  while (params_.plan_skip_passed && first < last) {
    const auto [ax, ay] = pos(path[first]);
    const auto [bx, by] = pos(path[first + 1]);
    if (std::hypot(bx - x_m, by - y_m) >= std::hypot(bx - ax, by - ay)) break;
    ++first;
  }
  std::size_t kept = path.size();
  if (aim && *aim >= 0)
    for (std::size_t k = first; k <= last && k < path.size(); ++k)
      if (path[k] == *aim) kept = k;
  // Every point r along the line to a path node within plan_corridor_m of some node. A point
  // with len - r <= corridor - kCorridorMarginM is within the corridor of the target node
  // itself, which any_within scans (the all-nodes grid holds every node's position), and so is
  // every later point: the loop ends there with the answer any_within would give. With |x|, |y|,
  // len below 1e4 m the rounding of the point and of its squared distance is under 1e-10 m.
  const double covered = params_.plan_corridor_m - kCorridorMarginM;
  const bool bounded = std::abs(x_m) < 1e4 && std::abs(y_m) < 1e4;
  auto in_mapped_space = [&](double lx, double ly, double len) {
    const bool by_target = bounded && len < 1e4;
    for (double r = kMappedStepM; r < len; r += kMappedStepM) {
      if (by_target && len - r <= covered) return true;
      if (!map_.any_within(x_m + lx * r / len, y_m + ly * r / len, params_.plan_corridor_m)) return false;
    }
    return true;
  };
  // With `aim`, nodes within plan_aim_reached_m are reached: aiming at the node the animat
  // stands on gives a direction that turns as it moves (the orbit of the issue).
  const double reached_m = aim ? std::max(kUnderfootM, params_.plan_aim_reached_m) : kUnderfootM;
  for (std::size_t k = last + 1; k-- > first;) {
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
    bool ok = (free_m >= len + params_.link_free_margin_m || k == first) && in_mapped_space(lx, ly, len);
    if (!ok && k == kept) ok = free_m >= len && in_mapped_space(lx, ly, len);  // relaxed
    if (ok || (k == first && !aim)) {
      if (aim) *aim = path[k];
      return dir;
    }
  }
  // With `aim`, no node passed the tests: the first path node not passed and beyond reach (the
  // way the path leaves).
  for (std::size_t k = first; aim && k < path.size(); ++k) {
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

// The nodes within plan_here_radius_m of (x_m, y_m) that the sonars do not see behind an obstacle,
// with their distances, in for_each_within's order: the candidates for every place's path start.
// sonar.at interpolates two ranges r0, r1 >= 0 with weights 1 - w, w in [0, 1]: rounded, at
// least min(r0, r1) (1 - 2^-53)^3, so a node nearer than 0.999999 of the least range is seen in
// any direction (no atan2 asked). A negative least range never skips the test; a NaN range is
// left out of the least, and an at() that reads it is NaN, which is not < d either.
void Navigation::near_starts(double x_m, double y_m, const SonarView& sonar) const {
  near_.clear();
  double least = kInf;
  for (double r : sonar.range_m) least = std::min(least, r);
  const double surely_seen = 0.999999 * least;
  map_.for_each_within(x_m, y_m, params_.plan_here_radius_m, [&](int j, double d2) {
    const double d = std::sqrt(d2);
    const Node& o = map_.nodes()[static_cast<std::size_t>(j)];
    if (d > kUnderfootM && d >= surely_seen && sonar.at(std::atan2(o.y_m - y_m, o.x_m - x_m)) < d) return;  // behind an obstacle
    near_.push_back({j, d});
  });
}

std::array<Vec36, kResourceTypes> Navigation::planner_from(int node, double x_m, double y_m, const SonarView& sonar,
                                                           const PlanContext& ctx) const {
  std::array<Vec36, kResourceTypes> p{};
  if (node < 0 || node >= map_.size()) return p;
  ensure_plan_cache();
  bool near_found = false;
  for (std::size_t r = 0; r < kResourceTypes; ++r) {
  if (ctx.starts) (*ctx.starts)[r].resize(fields_c_[r].size(), -1);
  if (ctx.aims) (*ctx.aims)[r].resize(fields_c_[r].size(), -1);
  place_bumps_[r].resize(fields_c_[r].size());
  for (std::size_t c = 0; c < fields_c_[r].size(); ++c) {
    const GoalField& field = fields_c_[r][c];
    const std::vector<double>& phi_ = field.phi;
    const std::vector<int>& next_ = field.next;
    // Start: the node near the animat (seen by the sonars) with the shortest way to a goal.
    if (!near_found) near_starts(x_m, y_m, sonar), near_found = true;  // the same for every place
    int start = -1, kept = -1;
    double here = kInf, kept_cost = kInf;
    const int prev_start = ctx.starts ? (*ctx.starts)[r][c] : -1;
    for (const auto& [j, d] : near_) {
      const double f = phi_[static_cast<std::size_t>(j)];
      if (f == kInf) continue;
      if (j == prev_start) kept = j, kept_cost = d + f;
      if (d + f < here) here = d + f, start = j;
    }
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
    double dir = pull_string(path_, x_m, y_m, sonar, aim);
    // Standing on the place's last node (every path node within reach): with plan_goal_centre,
    // toward the centre of the place's nodes, which surround the resource. A goal node can lie
    // 1.1 m from its resource; on it the plan gave no direction, and exp 3.1's taxon alone
    // (0.35 sqrt(Prox) m(E_P) < the striatum's 0.2 threshold at E_P = 0.5) selected none: the
    // animat stood there until the test timed out (9 of 20 tests at seed 2).
    if (std::isnan(dir) && params_.plan_goal_centre && std::hypot(field.cx_m - x_m, field.cy_m - y_m) > kCentreReachedM)
      dir = std::atan2(field.cy_m - y_m, field.cx_m - x_m);
    if (std::isnan(dir)) continue;
    const bool is_da = r == static_cast<std::size_t>(ResourceType::DA);
    if (is_da && params_.plan_danger_at_centre) dir = std::atan2(field.cy_m - y_m, field.cx_m - x_m);
    const bool danger = is_da && params_.plan_danger_sigma_rad > 0.0;
    add_bump(p[r], dir, std::exp(-here / params_.plan_decay_m) * arrival_factor(field, x_m, y_m, r, ctx.seen_mprox),
             danger ? params_.plan_danger_sigma_rad : params_.plan_bump_sigma_rad, place_bumps_[r][c]);
  }
  }
  return p;
}

// Routes into a wall. A node made while the estimate was off can lie across a wall in the map;
// as the start of a route (the nearest node with the shortest way, seen free by the sonars) its
// first link then runs through the wall, whose far end is aimed at when no farther node passes
// string pulling's test. The animat pushed against the wall toward it under the reflex until it
// died (exp1: 4 of the 5 condition-A deaths of session 17's reproduction, 1,300-1,400 s each).
// A route whose aim the current sonars see behind an obstacle nearer than route_block_range_m
// (and nearer than the aim), while the body heads within route_block_heading_rad of the aim (the
// route is being followed: without it a T-maze mapping run, whose routes nothing follows, dropped
// a good link at a corner; within 60 deg the trap stayed, the body turning in place 75 deg
// behind the plan), counts the time on its first link, net of route_block_recover per second
// otherwise; at route_block_after_s that link is dropped from planning (infinite length). The
// drop is the run's own: the map file keeps the link.
void Navigation::watch_routes(double x_m, double y_m, const SonarView& sonar, double dt_s) {
  link_block_s_.resize(map_.links().size(), 0.0);
  bool dropped = false;
  for (std::size_t r = 0; r < kResourceTypes; ++r) {
    if (r == static_cast<std::size_t>(ResourceType::DA)) continue;  // a route to keep away from
    for (std::size_t c = 0; c < fields_c_[r].size() && c < plan_starts_[r].size(); ++c) {
      const int start = plan_starts_[r][c], aim = plan_aims_[r][c];
      if (start < 0 || aim < 0) continue;
      const int next = fields_c_[r][c].next[static_cast<std::size_t>(start)];
      int link = -1;
      for (const auto& [v, l] : map_.adjacent(start))
        if (v == next && !link_dropped(static_cast<std::size_t>(l))) link = l;
      if (link < 0) continue;
      const Node& t = map_.nodes()[static_cast<std::size_t>(aim)];
      const double lx = t.x_m - x_m, ly = t.y_m - y_m, len = std::hypot(lx, ly);
      const double dir = std::atan2(ly, lx);
      const bool followed = std::abs(wrap_neg_pi(dir - sonar.heading_rad)) < params_.route_block_heading_rad;
      const bool behind = followed && len > kUnderfootM && sonar.at(dir) < std::min(len, params_.route_block_range_m);
      double& s = link_block_s_[static_cast<std::size_t>(link)];
      s = behind ? s + dt_s : std::max(0.0, s - params_.route_block_recover * dt_s);
      dropped = dropped || s >= params_.route_block_after_s;
    }
  }
  if (dropped) {
    ++version_, ++link_drops_;
    out_.blocked_links = static_cast<int>(std::count_if(link_block_s_.begin(), link_block_s_.end(),
                                                        [&](double t) { return t >= params_.route_block_after_s; }));
  }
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
  if (params_.plan_goal_centre) d = std::hypot(field.cx_m - x_m, field.cy_m - y_m);
  return std::clamp(d / params_.plan_arrive_m, 0.0, 1.0);
}

}  // namespace animat::nav
