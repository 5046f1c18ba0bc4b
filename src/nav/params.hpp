// Parameters of the topological navigation (MODEL.md §5; paper, section "Navigation", after
// Filliat 2001). The paper names the mechanisms (dense topological map, probability over nodes,
// disorientation D, Expl, BKA, Hebbian resource memory with forgetting, planning vectors P(res))
// but gives none of these numbers: every value below is this project's choice, documented in
// src/nav/README.md and at the top of map.hpp / navigation.hpp. Units are in the names.
#pragma once

namespace animat::nav {

struct NavParams {
  // ---- Mode --------------------------------------------------------------------------------
  // false: condition B of experiment 1 ("no map"): no nodes, D = 0, BKA = 0, P = 0 (so Plan = 0)
  // and Expl is a random-walk bump.
  bool use_map = true;

  // ---- Perception matching (map.hpp, "Matching measure") ------------------------------------
  // Camera term: mean absolute gray difference over the 36 sectors, as a fraction of 255.
  double match_camera_sigma = 0.08;   // 0.08 = a mean difference of 20 gray levels is 1 sigma
  // Sonar term: the 8 readings, each compared with the node's reading interpolated at the same
  // allocentric direction, error e_k over sigma_k.
  double match_sonar_sigma_m = 0.30;  // sonar noise is +-0.10 m; 0.3 m ~ 0.5 m of displacement
  // A reading compared between two of the node's sonars (fraction w of the 45 deg step) gets
  // sigma^2 + (gain * min(w, 1 - w) * |r_a - r_b|)^2: the interpolation is unreliable there.
  double match_sonar_interp_gain = 2.0;
  // q = (d_cam/sigma_cam)^2 + mean_k (e_k/sigma_k)^2; likelihood exp(-q/2).
  // A node "matches" the current perception when q <= match_q_max.
  double match_q_max = 4.0;

  // ---- Map growth ---------------------------------------------------------------------------
  double node_spacing_m = 0.5;        // create a node when no node is nearer than this to the estimate...
  double match_radius_m = 1.0;        // ...and no node within this radius matches the perception
  double link_radius_m = 1.5;         // a new node is linked to every node within this radius...
  double link_free_margin_m = 0.2;    // ...whose direction both nodes' sonars see free this far
                                      // beyond it (no link through a wall)
  double link_switch_max_m = 0.8;     // a change of best node between nodes this close links them
  double anchor_pull = 0.05;          // fraction of the residual to the new best node removed
                                      // at each change of node (the map's pull against drift)
  double closure_residual_m = 1.0;    // a change of node this far from the odometric estimate
                                      // is a perceptual re-localisation (loop closure)...
  double closure_min_prob = 0.6;      // ...accepted (and linked) only with this posterior
  double closure_ratio = 2.0;         // ...and this many times the old anchor's posterior
  bool closure_link_checked = false;   // ...linked only if the dense-link test passes (no path
                                      // through a wall from a wrong estimate)
  bool links_checked = false;         // every link (change of best node, a new node's link to
                                      // the anchor) only under the dense-link test: an exp1 map
                                      // linked a corridor node to a room node across a wall
                                      // while the estimate was 0.55 m off
  bool link_isolated_to_anchor = false;  // ...except that a new node no checked link joins is
                                      // linked to its anchor (the way the animat came): the
                                      // tests' maps fell apart into pieces no route joined
  bool link_isolated_seen_free = false;  // ...only if the animat came from it or either sonar
                                      // sees the link free, else to the nearest node either sees
                                      // free, else to none: an exp 1 anchor adopted across a wall
  bool link_sonar_chord = false;      // the dense-link test's free range along the link is the
                                      // chord through the two stored echoes either side of it
                                      // (SonarView::chord_at), not their interpolation
  double relax_rate = 0.5;            // relaxation step toward the links' mean (0 = no relaxation)
  int relax_sweeps_per_update = 1;    // Jacobi sweeps over the whole map per update (until converged)

  // ---- Localisation (navigation.hpp, "Position estimate") -----------------------------------
  double predict_sigma_base_m = 0.15;     // prediction kernel width at zero displacement
  double predict_sigma_per_m = 0.15;      // ...growing with the displacement since the anchor
  double predict_floor = 1e-4;            // probability mass spread uniformly over the nodes
  // Observation model: L = outlier + (1 - outlier) exp(-q/2). The outlier term (a perception the
  // map cannot explain: a passing resource, a removed one, aliasing) keeps a poor match at a
  // predicted node ahead of a good match far from the prediction (only the floor's mass).
  double outlier_likelihood = 0.01;
  double lost_after_s = 0.0;              // > 0: after this long with the most probable node's
  double lost_q_min = 8.0;                // match q above this, re-localise globally (lost)...
  double lost_radius_m = 0.0;             // ...among the nodes this near the estimate (0: all)
  double map_start_sigma_m = 0.0;         // > 0: a loaded map (set_map) starts localised at its
                                          // node 0, the mapping run's start and the tests', within
                                          // this spread; 0: unknown until the first update
                                          // localises globally from the perception
  double prune_relative = 1e-3;           // hypotheses below this fraction of the best are dropped
  int max_hypotheses = 32;                // at most this many anchors propagate

  // ---- Disorientation D ---------------------------------------------------------------------
  double d_rise_per_node = 0.05;     // D += (1 - D) * this, at every node creation
  double d_fall_tau_s = 20.0;        // D *= exp(-dt / tau) while localised at a known node
  double known_age_s = 60.0;         // a node is "known" this long after its creation

  // ---- Expl and BKA -------------------------------------------------------------------------
  double expl_range_m = 3.0;          // look this far along each direction (capped by the sonars)
  double expl_step_m = 0.5;           // sampling step along a direction
  double expl_clearance_m = 0.3;      // stop this short of the sonar-measured obstacle
  double expl_novel_min_m = 0.5;      // a point this close to a node is mapped (novelty 0)...
  double expl_novel_full_m = 1.0;     // ...this far from every node is unmapped (novelty 1)
  int expl_spread_channels = 3;       // bump half-width (channels) of the direction profile
  // Focus (vectors.cpp): Expl as one bump of height 1 toward the chosen novel direction
  // instead of the spread novelty profile. Off here (the navigation tests drive with the
  // profile); the simulation turns it on (sim/simulation.hpp), since the ventral GPR cannot
  // select a broad profile.
  bool expl_focus = false;
  bool expl_focus_keep = true;        // keep the focused direction while it stays novel
  double expl_focus_turn_cost = 0.3;  // novelty a half-turn away from the previous choice costs
  double expl_local_min = 0.2;        // below this, local novelty is absent: head for a frontier node
  double expl_local_keep_min = 0.2;   // a kept focus direction stays while this novel (hysteresis)
  double expl_keep_reach_margin_m = 0.0;  // ...seen this far beyond the sonar-capped reach (the
                                          // sonar noise must not make it come and go)
  // > 0: the kept focus direction's free range is the longest the sonars read along it within
  // this long (renewed by any reading at least as long), not the last read alone. A beam grazing
  // a wall end read 0.7 or 4 m as the body turned by 0.5 deg, the focus and a frontier behind
  // the animat took turns tick by tick, and the ventral loop, never given 0.1 s of one drive,
  // selected nothing: exp1 animats stood like that for 900-1,600 s until they died. Turning at
  // 10 deg/s, the next beam sweeps the kept direction within 4.5 s (src/sim/README.md, "No trap").
  double expl_keep_free_memory_s = 0.0;
  double expl_keep_free_radius_m = 0.1;  // ...read from within this of the estimate now (a
                                         // free range is only known from where it was read)
  double expl_keep_free_after_s = 0.0;   // ...once the estimate has stayed there this long (an
                                         // animat on the spot, not one turning at a junction)
  double expl_visited_m = 0.0;        // > 0: a point this near a place the estimate has been is
                                      // mapped for Expl (nav/visited.hpp; 0: nodes alone map)
  double expl_frontier_height = 0.8;  // height of the bump toward the nearest frontier node
  // A node is a frontier when its own stored sonars see a free, unmapped point (every 30 deg).
  // false: the two nearest beams interpolated; true: the lesser of the two (a wall corner
  // between two beams does not open onto the walled-off space behind it).
  bool frontier_sonar_min = false;
  // true: also along each stored beam's own axis, as far as that beam read (a measurement, not
  // an interpolation): with the lesser of two beams 45 deg apart, a 1.2 m corridor's mouth seen
  // from 0.5 m (one beam down it, its neighbours on the walls) was never a frontier.
  bool frontier_sonar_axes = false;
  double expl_random_height = 0.5;    // height of the random-walk bump without a map (condition B)
  double expl_random_height_mapped = 0.5;  // ...and with a map that has no frontier left
  double random_walk_sigma_rad_per_sqrt_s = 0.5;  // heading diffusion of the random walk
  double random_walk_blocked_m = 0.6;             // re-draw the walk's heading when the sonar
                                                  // in that direction reads less than this
  double random_walk_blocked_mapped_m = 0.6;      // ...and with a map (use_map; the one above
                                                  // is the walk without a map, condition B)
  int frontier_refresh_per_update = 8;            // frontier flags recomputed per update (rolling)

  // ---- Resource memory (Hebbian, per resource type) ----------------------------------------
  double hebb_learn_rate_per_s = 2.0;     // w -> 1 at rate a * this while the resource is usable
  double hebb_forget_rate_per_s = 0.02;   // the paper's "gain": w -> 0 at rate a * this while an
                                          // associated node is active and the resource is absent
  double hebb_absent_mprox_max = 0.3;     // "absent" = not usable and mProx below this
  double hebb_active_min = 0.1;           // node activity a = p / max p; below this, no learning
  double hebb_learn_radius_m = 0.0;       // > 0: learn only at active nodes this close to the
                                          // estimate (a goal is a place where
                                          // the resource is usable, not any node with 0.1 of
                                          // the peak: those were 0.9-1.9 m from E_P in exp1)

  // ---- Planning (navigation.hpp, "Planning") -----------------------------------------------
  double plan_min_weight = 0.05;      // nodes with a weaker association are not goals
  double plan_decay_m = 8.0;          // proximity = w * exp(-path length / this)
  bool plan_per_place = true;         // a bump toward every goal place (false: the nearest only)
  double plan_place_radius_m = 2.0;   // associated nodes this close (single linkage) are one place
  double plan_here_radius_m = 1.0;    // the path starts at a node this close (seen by the sonars)
  double plan_lookahead_m = 3.0;      // string pulling: aim at most this far along the path, at
                                      // the farthest path node whose straight line from the
  double plan_corridor_m = 0.6;       // animat stays within this of some node and is sonar-free
  bool plan_sonar_min = false;        // string pulling sees free the lesser of the two nearest
                                      // sonars (interpolating them saw past wall ends: exp1)
  bool plan_visibility_from_target = false;  // the sonar test of string pulling from the target
                                             // node's stored sonars (static), not the current
                                             // ones (they turn with the body)
  double plan_arrive_m = 0.0;         // > 0: the last metre belongs to the taxon: a place's bump
                                      // fades linearly to 0 as the estimate comes within this of
                                      // the place's nearest goal node, while the resource is
                                      // seen (mProx >= plan_arrive_mprox_min)
  double plan_arrive_mprox_min = 0.3;
  bool plan_goal_centre = false;      // arrive at the centre of a place's goal nodes (weighted by
                                      // the association), not at its nearest node (planner.cpp)
  double plan_aim_reached_m = 0.3;    // a kept string-pulling aim this close is reached: aim further
  bool plan_skip_passed = false;      // string pulling never aims at a path node the animat has
                                      // passed (nearer the next path node than that node is): the
                                      // fallback aim was a kept start behind the animat
  double plan_start_keep_m = 0.0;     // > 0: the path keeps the previous update's start node
                                      // while its cost is within this of the best start's
  double plan_bump_sigma_rad = 0.35;  // angular width (~20 deg) of the bump in P(res) and BKA
  double plan_danger_sigma_rad = 0.0;  // > 0: the width of P(DA)'s bumps instead: the route toward
                                      // the danger and a route past it aim at nodes 10-30 deg apart,
                                      // and a bump as narrow as the goal's missed what it inhibits
  // true: P(DA)'s bump points at the danger place's centre (its nodes' association-weighted
  // centre: the dangerous area), its height still exp(-path / plan_decay_m). The route toward
  // the danger's nearest node (string pulling's aim) can leave the start 50 deg off the route
  // that passes the danger: exp 3.1's learned nodes reached 1.6 m short of the area, the bump
  // pointed into the start room's corner and E_P1's route past the danger was not inhibited.
  bool plan_danger_at_centre = false;
  double route_block_after_s = 0.0;   // > 0: a route whose aim lies behind an obstacle the
                                      // sonars see within route_block_range_m loses its first
                                      // link from planning once that has lasted this long (net:
                                      // the count falls at route_block_recover per second
                                      // otherwise)
  double route_block_range_m = 1.0;
  double route_block_heading_rad = 1.57;  // ...counted while the body heads within this of the aim (90 deg)
  double route_block_recover = 0.1;
};

}  // namespace animat::nav
