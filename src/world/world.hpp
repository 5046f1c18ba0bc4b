// The simulated world: a Box2D 2.4.1 world with static walls, the animat as a dynamic disc,
// and the resources as zones (paper, "Experimental setup"; MODEL.md §4).
//
// Kinematics (paper: 40 cm/s, 10 deg/s). Each step the animat first turns toward the commanded
// allocentric heading by at most turn_rate * dt, then drives forward at
//     v = speed * max(0, cos(remaining heading error))
// so it goes full speed once aligned, slows while the target direction is off to the side,
// and turns in place when the target is 90 deg or more away. The paper gives no such law;
// this one keeps the turning radius small when a sharp turn is asked (at 10 deg/s a car-like
// full-speed turn would need 2.3 m, more than our corridors), and it is smooth, so headings
// near the current one are followed without stopping. Turning in place commits to the side it
// started on until the target is within 90 deg (set_turn_commit; see World::step). Box2D then moves the disc with that
// velocity and resolves the contacts with the walls (edges, two-sided), so the animat slides
// along a wall and never passes through one. The heading is kept by us (the disc has a fixed
// rotation in Box2D); Box2D works in float, so poses are exact to about 1 um.
//
// Resources are not physical obstacles: the animat may drive over a resource square (the
// paper's "ingesting", "digesting" and "dangerous" zones, and experiment 3.1 needs the animat
// to cross a dangerous area). The camera sees a present resource as the four sides of its
// square (gray 255, 127 or 31) in front of whatever is behind; the sonars do not see it.
// A resource's state follows the scene by simulated time: absent before appear_s, from
// disappear_s on, in a phase it is not present in, or when a protocol row or the user removes
// it; exhausted once its capacity has been used up; present otherwise.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "world/scene.hpp"

class b2World;
class b2Body;

namespace animat::world {

// What the motor layer asks for. The heading is allocentric (radians, 0 = +x, counter-
// clockwise). translate = false: the animat stands still, and turns toward heading_rad
// only if rotate is true.
struct MotorCommand {
  bool translate = false;
  double heading_rad = 0.0;
  bool rotate = true;
};

enum class ResourceState { Present, Absent, Exhausted };
const char* resource_state_name(ResourceState s);  // "present", "absent", "exhausted"

struct Resource {
  ResourceSpec spec;
  ResourceState state = ResourceState::Present;
  double remaining = 0.0;      // what it can still give (capacity; infinity when unlimited)
  bool removed = false;        // removed by a protocol row or the user, whatever the schedule
};

// A segment the camera can see: a wall, or one side of a present resource square.
struct VisualSegment {
  Vec2 a, b;
  int gray = 0;
  int resource = -1;  // index into resources(), or -1 for a wall
};

class World {
 public:
  // `absent` lists resource labels removed for the whole run (protocol rows, control runs).
  explicit World(const Scene& scene, Phase phase = Phase::Test, const std::vector<std::string>& absent = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances the world by dt_s > 0 seconds under `cmd`. Throws std::runtime_error if the
  // command or the resulting state is not finite (with the simulated time).
  void step(double dt_s, const MotorCommand& cmd);

  // ---- read access (renderer, recorder, metrics, senses) ----
  const Scene& scene() const { return scene_; }
  Phase phase() const { return phase_; }
  double time_s() const { return t_s_; }
  Pose pose() const { return pose_; }
  Vec2 position() const { return {pose_.x_m, pose_.y_m}; }
  double radius_m() const { return scene_.body.radius_m; }
  const std::vector<Wall>& walls() const { return scene_.walls; }
  const std::vector<Resource>& resources() const { return resources_; }
  // Walls then the sides of the present resources; `visual_version()` changes whenever
  // this list does (a resource appeared, was removed, exhausted or moved).
  const std::vector<VisualSegment>& visual_segments() const { return visual_; }
  unsigned long visual_version() const { return visual_version_; }
  // Whether the disc touches a wall after the last step, and for how long it has without a
  // break (s).
  bool in_contact() const { return in_contact_; }
  double contact_duration_s() const { return contact_duration_s_; }
  // Ground-truth path length since the start (m); odometry reads increments of it.
  double distance_travelled_m() const { return distance_m_; }
  // Speed actually commanded in the last step (m/s), after the turning law.
  double last_speed_mps() const { return last_speed_mps_; }

  // ---- resources ----
  // Index of the nearest present resource of type t that is usable: centre within
  // usable_distance_m (0.70 m) of the animat's centre, and no wall between the two centres.
  // -1 when none.
  int usable_resource(ResourceType t) const;
  // Takes up to `amount` from resource i (its capacity); returns what was taken. A resource
  // whose capacity reaches 0 becomes exhausted.
  double consume(int i, double amount);
  // Live edits (protocols, the live window): remove or restore a resource, move it.
  void set_removed(int i, bool removed);
  void move_resource(int i, Vec2 centre);
  // Adds a resource (the live window, scripts); returns its index. Throws std::invalid_argument
  // if its label is empty or already used, or its size or capacity is not positive.
  int add_resource(const ResourceSpec& spec);
  // Index of the resource labelled `label`, -1 if none.
  int resource_index(const std::string& label) const;
  // Puts the animat at a pose (protocols, tests); clears the contact state.
  void set_pose(const Pose& p);

  // Turning in place commits to a side (see the kinematics note). Off by default (the reflex
  // tests' random headings are driven without it); the simulation turns it on (ModelParams).
  void set_turn_commit(bool on) { turn_commit_ = on; }

  // A step with the disc alone (no contact, its box inside its broad-phase box) moves it without
  // Box2D's step, the same bits (World::step_alone). On by default; the tests compare it with
  // every step taken by Box2D. alone_steps(): how many steps took that path.
  void set_alone_steps(bool on) { alone_on_ = on; }
  long alone_steps() const { return alone_steps_; }

 private:
  void update_resource_states(bool force_rebuild);
  void rebuild_visual();
  bool step_alone(float dt_s);

  Scene scene_;
  Phase phase_;
  bool turn_commit_ = false;
  int turn_side_ = 0;  // +1 counter-clockwise, -1 clockwise, 0: not turning in place
  std::unique_ptr<b2World> b2_;
  b2Body* body_ = nullptr;
  // step_alone: whether it may run (on, and a Box2D step of dt alone_dt_ since the start or the
  // last set_pose), the disc's broad-phase proxy, the count of steps it took.
  bool alone_on_ = true, alone_ready_ = false;
  float alone_dt_ = 0.0f;
  int proxy_id_ = -1;
  long alone_steps_ = 0;
  Pose pose_;
  double t_s_ = 0.0, distance_m_ = 0.0, contact_duration_s_ = 0.0, last_speed_mps_ = 0.0;
  bool in_contact_ = false;
  std::vector<Resource> resources_;
  std::vector<VisualSegment> visual_;
  unsigned long visual_version_ = 0;
};

// One metabolism step with the world's resources: `act` uses the nearest usable resource of
// its type (E_P for ReloadEp, E for ReloadE), limited by what that resource still holds, and
// depletes it by what was taken. Returns the index of the resource used (-1: none usable, the
// act did nothing; E still falls).
int step_metabolism(World& world, Metabolism& m, double dt_s, ConsummatoryAct act);

}  // namespace animat::world
