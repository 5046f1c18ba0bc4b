// Topological navigation (paper, section "Navigation", after Filliat 2001; MODEL.md §3 and §5).
//
// Sees only the animat's Perception (camera grays, sonars, odometric distance, compass): never
// ground truth. One update() per sensor read. Pipeline of an update:
//
//   odometry  ->  prediction  ->  correction  ->  re-anchoring / loop closure  ->  node creation
//     ->  relaxation  ->  D  ->  Hebbian resource memory  ->  Dijkstra  ->  P(res), BKA, Expl
//
// Position estimate (choices the paper leaves open; values in params.hpp):
// - Dead reckoning: d = odometry_distance_m * (cos, sin)(compass_heading_rad), summed into
//   `offset`, the displacement since the animat was last "anchored" at the most probable node.
//   The continuous estimate is x = pos(anchor) + offset.
// - Prediction: from the anchor distribution p0 (the posterior at the last change of the most
//   probable node, pruned to max_hypotheses), each hypothesis i moves by the same offset:
//   pred_j = sum_i p0_i exp(-|pos_j - pos_i - offset|^2 / 2 s^2), s = base + per_m * |offset|
//   (node positions come from the links by relaxation, so this is odometry along the links);
//   then pred = (1 - floor) pred + floor / N, so a kidnapped animat can re-localise.
// - Correction: post_j = pred_j * (outlier + (1 - outlier) exp(-q_j / 2)), q_j the perception
//   distance (map.hpp). The outlier term keeps a poor match near the prediction ahead of a
//   good one far from it: re-localisation happens within the prediction's support.
// - When the most probable node changes from i to j, the residual r = pos_i + offset - pos_j
//   becomes the new offset, and the estimate is pulled by anchor_pull of its distance toward
//   the midpoint of i and j, along their axis: the change says the animat is crossing the
//   perceptual boundary between the two (pulling toward j itself would push the estimate
//   forward at every change: a bias). This is a complementary filter: odometry is kept for the
//   short term and the map pulls the estimate against drift at every change of node, so that
//   one noisy match moves it by little. If |r| exceeds closure_residual_m the change is a
//   perceptual re-localisation: accepted only when post_j >= closure_min_prob and
//   post_j >= closure_ratio post_i, it shrinks the offset to (1 - pull) r and adds a
//   loop-closure link i -> j carrying the odometric displacement (only under the dense-link
//   test with closure_link_checked), which the relaxation spreads over the map.
// - A node is created at x when no node is nearer than node_spacing_m and no node within
//   match_radius_m matches the perception (q <= match_q_max). It is linked to the anchor and to
//   every node within link_radius_m whose direction both nodes' sonars see free; it becomes the
//   anchor with probability 1. Likelihoods are computed for the nodes the prediction reaches
//   (the others, holding only the floor's mass, cannot become the best node).
//
// - Lost: when the most probable node has not matched the perception for lost_after_s, the next
//   update re-localises from a uniform prediction over the nodes within lost_radius_m of the
//   estimate (all nodes with 0): a global search re-localised a T-maze animat onto the look-alike
//   end of the other branch (navigation.cpp, lost_prior).
//
// Disorientation D in [0, 1]: D += (1 - D) d_rise_per_node at each creation; D *= exp(-dt/tau)
// while the most probable node is "known" (created at least known_age_s ago, or loaded) and
// matches the perception; unchanged otherwise. So it rises in unmapped regions and only falls
// in well-known ones (paper: "only decreases when it spends time in well known areas").
//
// Resource memory (Hebbian, per type E, Ep, DA), activity a_j = post_j / max post (nodes with
// a >= hebb_active_min): while the resource is usable (A(res) = 1),
//   w_j <- 1 - (1 - w_j) exp(-learn a_j dt);
// while it is absent (not usable and mProx(res) < hebb_absent_mprox_max) at an associated node,
//   w_j <- w_j exp(-forget a_j dt)          (forgetting; `forget` is the paper's gain).
//
// Planning, per resource type and goal place (the associated nodes, w >= plan_min_weight,
// grouped by single linkage within plan_place_radius_m: one place per resource as far as the
// map tells): a goal field phi by multi-source Dijkstra from the place's nodes (each starting
// at -plan_decay_m ln w), over the links (length: the
// larger of the odometric displacement and the relaxed position difference, so a wrong loop
// closure is no shortcut). The path starts at the node near the animat (within
// plan_here_radius_m, seen by the sonars) with the smallest |x - node| + phi; its direction is
// given by string pulling: the farthest path node at most plan_lookahead_m along the path whose
// straight line from the animat stays in mapped space (within plan_corridor_m of some node) and
// is free for the current sonars, never (plan_skip_passed) a path node the animat is already
// nearer the next one than. P(res) is a bump of width plan_bump_sigma_rad (P(DA):
// plan_danger_sigma_rad, when set) at that direction, of height exp(-phi_here / plan_decay_m) =
// max_g w_g exp(-path length / decay): the proximity of the resource (sector k = allocentric
// k * 10 deg); P(res) is the maximum of the places' bumps, so two E_P resources in two
// directions give two bumps. Near a place the bump fades (plan_arrive_m, while the resource is
// seen), measured to the place's association-weighted centre with plan_goal_centre; standing
// on its last node (no path node beyond reach) the bump then points at that centre, which lies
// among the nodes where the resource was usable. Goal fields are cached, a type's recomputed
// only when nodes, links, positions or its associations change. With route_block_after_s, a
// route whose aim the sonars see behind a near obstacle while the body heads its way loses its
// first link (infinite length) once that has lasted long enough (watch_routes, planner.cpp).
// BKA: the same string pulling along the shortest path from the anchor to the nearest known
// node (height 1), zero while the anchor is known. Expl: local novelty of points along each
// direction, up to the sonar-measured obstacle (a point is novel when far from every node),
// spread over neighbouring channels; with no local novelty, a bump toward the nearest frontier
// node (a node from which its own sonars saw a free, unmapped direction); with no frontier, a
// random-walk bump.
//
// Plan fusion (MODEL.md §3): Plan = clamp(1 - prod_{E, Ep}(1 - m(res) P(res)) - m(DA) P(DA), 0, 1).
// No-map mode (condition B of experiment 1): no nodes, D = 0, BKA = 0, P = 0, Expl random walk.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "animat/perception.hpp"
#include "nav/map.hpp"
#include "nav/params.hpp"

namespace animat::nav {

using Vec36 = std::array<double, kCameraSectors>;

struct NavOutput {
  double d = 0.0;                             // disorientation D in [0, 1]
  Vec36 expl{}, bka{};                        // in [0, 1]
  std::array<Vec36, kResourceTypes> p{};      // P(E), P(Ep), P(DA) in [0, 1]
  int node = -1;                              // most probable node (-1: no map)
  double node_x_m = 0.0, node_y_m = 0.0;      // its position (map frame)
  double x_m = 0.0, y_m = 0.0;                // continuous estimate: pos(anchor) + offset
  double odo_x_m = 0.0, odo_y_m = 0.0;        // pure dead reckoning (for comparison only)
  int node_count = 0, link_count = 0;
  bool created = false;                       // a node was created by this update
  int closures = 0;                           // loop closures so far (perceptual re-localisations)
  int blocked_links = 0;                      // links dropped from planning (route_block_after_s)
};

// Motivations that weight the planning vectors (MODEL.md §3): m(E), m(Ep), m(DA) = F.
struct PlanMotivations {
  double m_e = 0.0, m_ep = 0.0, m_da = 0.0;
};

// Plan = clamp(1 - (1 - m(E) P(E)) (1 - m(Ep) P(Ep)) - m(DA) P(DA), 0, 1), per direction.
Vec36 fuse_plan(const std::array<Vec36, kResourceTypes>& p, const PlanMotivations& m);

class Navigation {
 public:
  Navigation(const NavParams& params, uint64_t seed);

  const NavOutput& update(const Perception& in);
  const NavOutput& output() const { return out_; }
  Vec36 plan(const PlanMotivations& m) const { return fuse_plan(out_.p, m); }

  const NavParams& params() const { return params_; }
  // Live change of the Hebbian forgetting rate (the live window, scripts); >= 0.
  void set_hebb_forget_rate_per_s(double r) { params_.hebb_forget_rate_per_s = r; }
  const TopoMap& map() const { return map_; }
  const std::vector<double>& probabilities() const { return post_; }  // one per node

  // The planning vectors P(res) as seen from `node` with the animat at (x_m, y_m): a function
  // of the map alone (the update uses it with the anchor and the estimate). Not pure in the
  // C++ sense: it refreshes mutable caches (the goal fields and link lengths, rebuilt when the
  // map's version and what they are built from changed, the places' bumps, and scratch
  // buffers), which change no result. Not thread-safe.
  // Obstacle ranges seen from there (for the string pulling) are the node's stored sonars, or
  // the given ones (update() passes the current readings).
  std::array<Vec36, kResourceTypes> planner_from(int node, double x_m, double y_m) const;
  // What the update adds to the map-only planner: the current mProx per type (with plan_arrive_m >
  // 0, a place's bump fades within plan_arrive_m of its goal nodes while its resource is seen:
  // the taxon's last metre) and the path start chosen per place at the previous update
  // (in/out: kept while within plan_start_keep_m of the best start's cost).
  struct PlanContext {
    const std::array<double, kResourceTypes>* seen_mprox = nullptr;
    std::array<std::vector<int>, kResourceTypes>* starts = nullptr;
    std::array<std::vector<int>, kResourceTypes>* aims = nullptr;  // string-pulling aim per place
  };
  std::array<Vec36, kResourceTypes> planner_from(int node, double x_m, double y_m, const SonarView& sonar) const;
  std::array<Vec36, kResourceTypes> planner_from(int node, double x_m, double y_m, const SonarView& sonar,
                                                 const PlanContext& ctx) const;

  // Replaces the map by a saved one: every node is known, D = 0, the position is unknown until
  // the next update localises globally from the perception (or reset_pose() sets a prior).
  void save_map(const std::string& path, const MapOrigin& origin) const { map_.save(path, origin); }
  void load_map(const std::string& path);
  void set_map(TopoMap m);
  // Prior: the animat is at (x_m, y_m) of the map frame, within about sigma_m.
  void reset_pose(double x_m, double y_m, double sigma_m);
  // Drops what the update keeps only to save work (the frontier tests' geometry, the local
  // novelty's points, the kept bumps, what the goal fields were built from: at the next change
  // of the map's version every type's are built again): the next update computes it afresh, to
  // the same bits (tests compare a run that drops it before each update).
  void forget_caches();

 private:
  struct Hyp {
    int node;
    double p;
  };
  void update_no_map(const Perception& in, double dt_s);
  void localise(const Perception& in);
  void maybe_create(const Perception& in);
  void check_lost(const Perception& in, double dt_s);
  void predict();
  void correct(const Perception& in);
  void rebuild_p0(int best);
  void change_anchor(int best);
  void lost_prior();  // the prediction once lost (lost_radius_m)
  double mismatch_s_ = 0.0;  // how long the anchor has not matched the perception (check_lost)
  void update_d(const Perception& in, double dt_s);
  bool update_memory(const Perception& in, double dt_s);  // true if an association changed
  void refresh_frontiers();
  bool novel_direction_from_node(int i) const;
  // Per node, the frontier direction (index) where the last test found a novel point: the next
  // test starts there (its answer, whether any point of any direction is novel, is the same in
  // any order, and a frontier that stays one is then confirmed by its first direction).
  mutable std::vector<int> frontier_dir_;
  // Per node, the map geometry (TopoMap::geometry_version) its last test found it a frontier on
  // (kNoGeometry: none): the test reads only the node's stored sonars and the nodes' positions,
  // so while the geometry is unchanged it would find the same direction again, and
  // refresh_frontiers skips it.
  static constexpr uint64_t kNoGeometry = ~uint64_t{0};
  std::vector<uint64_t> frontier_geometry_;
  bool frontier_test(int i);  // novel_direction_from_node, with the geometry recorded
  void dijkstra(int source, std::vector<double>& dist, std::vector<int>& prev) const;
  void shortest_paths(std::span<const std::pair<double, int>> seeds, std::vector<double>& dist,
                      std::vector<int>& prev) const;
  double goal_direction(int goal, const std::vector<double>& dist, const std::vector<int>& prev, double x_m,
                        double y_m, const SonarView& sonar, bool& ok) const;
  void compute_vectors(const Perception& in, double dt_s);
  void random_walk(const Perception& in, double dt_s, Vec36& out, double height, double blocked_m);
  // compute_vectors' stages (vectors.cpp).
  void paths_from_anchor();
  void bka_vector(double x, double y, const SonarView& sonar);
  Vec36 local_novelty(double x, double y, const Vec36& free_m, int kept_k = -1) const;
  struct NoveltyRule;
  double point_novelty(const NoveltyRule& rule, double x_m, double y_m, std::array<double, 2>& near) const;
  // local_novelty's sample points' novelties, per direction the first `known` of its points
  // (its loop visits a direction's points in order), for the estimate, map geometry and visited
  // grid they were computed on: the estimate stands still while the body turns on the spot, and
  // the points are then the same. And per sample point the position of the node last found
  // nearest it, kept while the geometry is unchanged: the points move a few cm per update, and
  // a node within expl_novel_min_m of a point mostly stays so.
  struct NoveltyPoints {
    double x_m = std::numeric_limits<double>::quiet_NaN(), y_m = 0.0;
    uint64_t geometry = 0, visited = 0;
    std::size_t per_dir = 0;  // points per direction, up to expl_range_m
    std::array<std::size_t, kCameraSectors> known{};
    std::vector<double> value;  // per direction, per_dir points
    uint64_t near_geometry = kNoGeometry;
    std::vector<std::array<double, 2>> near;  // as `value`; NaN: none
  };
  mutable NoveltyPoints novelty_points_;
  NoveltyPoints& novelty_points_at(double x_m, double y_m) const;  // kept, or reset for (x_m, y_m)
  int focus_channel(const Vec36& raw, double raw_max) const;
  void expl_vector(const Perception& in, double dt_s, double x, double y, const SonarView& sonar);
  void add_bump(Vec36& v, double dir_rad, double height) const;
  void add_bump(Vec36& v, double dir_rad, double height, double sigma_rad) const;
  // A bump's values per sector with what they were computed for: Expl's focus keeps its
  // direction for many updates, and its bump (36 exp) is then computed once; Expl's frontier
  // bump (kept with the focus's) and BKA's keep theirs while the estimate stands still (their
  // direction is the same then).
  struct KeptBump {
    double dir_rad = std::numeric_limits<double>::quiet_NaN(), height = 0.0, sigma_rad = 0.0;
    Vec36 value{};
  };
  void add_bump(Vec36& v, double dir_rad, double height, KeptBump& kept) const;  // plan_bump_sigma_rad
  void add_bump(Vec36& v, double dir_rad, double height, double sigma_rad, KeptBump& kept) const;
  KeptBump expl_bump_, bka_bump_;
  // Per resource type, per goal place (as fields_c_), its bump in P(res) (planner_from): computed
  // again only when its direction or height changes, which mostly stay while the estimate stands
  // still.
  mutable std::array<std::vector<KeptBump>, kResourceTypes> place_bumps_;
  bool known(int i) const {  // inline: BKA's search asks it of every node
    return t_s_ - map_.nodes()[static_cast<std::size_t>(i)].created_s >= params_.known_age_s;
  }
  void refresh_link_lengths() const;
  void ensure_plan_cache() const;

  NavParams params_;
  std::mt19937_64 rng_;
  TopoMap map_;
  NavOutput out_;

  bool started_ = false, lost_ = false;
  double t_prev_s_ = 0.0, t_s_ = 0.0;
  double odo_x_ = 0.0, odo_y_ = 0.0;
  int anchor_ = -1;
  double off_x_ = 0.0, off_y_ = 0.0;
  std::vector<Hyp> p0_;
  std::vector<double> post_, scratch_;
  double d_ = 0.0;
  int closures_ = 0;
  double rw_heading_rad_ = 0.0;
  double expl_dir_rad_ = 0.0;  // last focused exploration direction (expl_focus)
  bool expl_dir_valid_ = false;
  // expl_keep_free_memory_s: per direction, the longest free range read within the memory and
  // when it was read.
  // expl_keep_free_radius_m: where they were read (all are dropped when the estimate moves).
  std::array<double, kCameraSectors> free_mem_m_{}, free_mem_t_s_{};
  double free_mem_x_m_ = std::numeric_limits<double>::infinity(), free_mem_y_m_ = free_mem_x_m_;
  double free_mem_since_s_ = 0.0;  // when the estimate came there
  void remember_free(const Vec36& free_m, double x_m, double y_m);
  // Within link_radius_m and free for both nodes' sonars (the dense-link test).
  bool reachable_between(int i, int j) const;
  double link_free_m(int k, double dir_rad) const;  // node k's free range for the link tests
  // The node a new node no checked link joins is linked to (link_isolated_seen_free); -1: none.
  int isolated_link_target(int from, int id) const;
  // The odometric path travelled since path_anchor_ became the anchor: a link to the anchor is
  // the way the animat came only if the path is about as long as the link.
  int path_anchor_ = -1;
  double path_m_ = 0.0;
  std::size_t frontier_cursor_ = 0;
  struct GoalField {
    std::vector<double> phi;  // path length to the place, from -decay ln w at its nodes
    std::vector<int> next;    // neighbour on the best path toward the place
    std::vector<int> goals;   // the place's goal nodes
    double cx_m = 0.0, cy_m = 0.0;  // their centre, weighted by the association (plan_goal_centre)
  };
  void goal_field(std::size_t r, const std::vector<int>& place, int which, GoalField& f) const;
  double arrival_factor(const GoalField& field, double x_m, double y_m, std::size_t r,
                        const std::array<double, kResourceTypes>* seen_mprox) const;
  std::array<std::vector<int>, kResourceTypes> plan_starts_, plan_aims_;  // PlanContext of update()
  // Routes into a wall (route_block_after_s, planner.cpp): per link, the seconds its route's aim
  // has lain behind an obstacle (net); at route_block_after_s the link is dropped from planning,
  // and its count is not touched again.
  void watch_routes(double x_m, double y_m, const SonarView& sonar, double dt_s);
  bool link_dropped(std::size_t k) const {
    return k < link_block_s_.size() && link_block_s_[k] >= params_.route_block_after_s;
  }
  std::vector<double> link_block_s_;
  double pull_string(const std::vector<int>& path, double x_m, double y_m, const SonarView& sonar,
                     int* aim = nullptr) const;
  mutable std::vector<double> dist_, link_len_;
  mutable std::vector<int> heap_, heap_at_;  // shortest_paths' queue: nodes, each one's place (-1: none)
  mutable std::vector<int> prev_, path_;
  // Planning cache: goal fields per resource type, valid while version_ (bumped whenever nodes,
  // links, positions or associations change) equals cache_version_. At a change of version_ a
  // type's fields are built again only if what they are built from changed since (plan_inputs_:
  // the nodes' positions, the links and their drops, the type's associations, bit for bit), the
  // link lengths and the anchor's paths only if one of the first three did: a build on the same
  // inputs gives the same fields.
  uint64_t version_ = 0;
  mutable uint64_t cache_version_ = ~uint64_t{0};
  mutable std::array<std::vector<GoalField>, kResourceTypes> fields_c_;  // one per goal place
  mutable int anchor_field_node_ = -1;
  struct PlanInputs {
    bool valid = false;  // false: everything is built again at the next change of version_
    std::size_t links = 0;
    uint64_t drops = 0;
    std::vector<double> xy;                                 // per node, x and y
    std::array<std::vector<double>, kResourceTypes> assoc;  // per type, per node
  };
  mutable PlanInputs plan_inputs_;
  uint64_t link_drops_ = 0;  // the times watch_routes dropped a link
  bool plan_graph_changed() const;                // and records the graph's inputs
  bool plan_assoc_changed(std::size_t r) const;  // and records type r's associations
  void build_goal_fields(std::size_t r) const;
  void near_starts(double x_m, double y_m, const SonarView& sonar) const;  // into near_
  mutable std::vector<std::pair<int, double>> near_;  // planner_from's start candidates: node, distance
};

}  // namespace animat::nav
