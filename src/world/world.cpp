#include "world/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/errors.hpp"

// Box2D's profiling timer (box2d/b2_timer.h). b2World::Step, b2Island::Solve and b2TimeOfImpact
// time themselves with it, about 24 gettimeofday calls a step (~50 ns each here), only to fill
// b2World::GetProfile and b2_toiTime, which nothing reads: more time than the step's own
// arithmetic when the animat touches no wall. libbox2d calls the timer through its PLT, and the
// executable's definitions of a symbol come first, so these replace the library's in every
// binary that links animat_world: a timer that reads no clock and always gives 0 ms. Nothing
// else in Box2D reads it (world_test: World.Box2DTimerReadsNoClock).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace animat::world {

namespace {

// The broad-phase proxy of `f` (its only child), or -1 if the disc's fixture has none.
int disc_proxy(const b2World& w, const b2Fixture* f) {
  struct Find {
    const b2BroadPhase* bp;
    const b2Fixture* f;
    int id = -1;
    bool QueryCallback(int proxy) {
      if (static_cast<const b2FixtureProxy*>(bp->GetUserData(proxy))->fixture == f) id = proxy;
      return id < 0;
    }
  } find{&w.GetContactManager().m_broadPhase, f};
  find.bp->Query(&find, f->GetAABB(0));
  return find.id;
}

}  // namespace

const char* resource_state_name(ResourceState s) {
  return s == ResourceState::Present ? "present" : s == ResourceState::Absent ? "absent" : "exhausted";
}

World::World(const Scene& scene, Phase phase, const std::vector<std::string>& absent)
    : scene_(scene), phase_(phase), b2_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  b2_->SetAllowSleeping(false);
  b2BodyDef wd;  // static by default
  b2Body* walls = b2_->CreateBody(&wd);
  for (const auto& w : scene_.walls) {
    b2EdgeShape e;
    e.SetTwoSided(b2Vec2(static_cast<float>(w.a.x), static_cast<float>(w.a.y)),
                  b2Vec2(static_cast<float>(w.b.x), static_cast<float>(w.b.y)));
    b2FixtureDef fd;
    fd.shape = &e;
    fd.friction = 0.0f;  // slide along walls
    walls->CreateFixture(&fd);
  }
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.fixedRotation = true;
  bd.position.Set(static_cast<float>(scene_.start.x_m), static_cast<float>(scene_.start.y_m));
  body_ = b2_->CreateBody(&bd);
  b2CircleShape c;
  c.m_radius = static_cast<float>(scene_.body.radius_m);
  b2FixtureDef fd;
  fd.shape = &c;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  body_->CreateFixture(&fd);
  pose_ = scene_.start;
  pose_.heading_rad = wrap_pi(pose_.heading_rad);
  proxy_id_ = disc_proxy(*b2_, body_->GetFixtureList());

  for (const auto& spec : scene_.resources) {
    Resource r;
    r.spec = spec;
    r.remaining = spec.capacity;
    for (const auto& l : absent) r.removed = r.removed || l == spec.label;
    resources_.push_back(r);
  }
  update_resource_states(true);
}

World::~World() = default;

// A step of the disc alone, as Box2D would take it, without b2World::Step. Box2D 2.4.1's step
// (b2World::Step, Solve, b2Island::Solve, SolveTOI) with the disc the only moving body, no
// contact in the world (not even one whose fat boxes only overlap), no gravity, force or
// damping, a fixed rotation and the disc centred on the body's origin (the constructor's): the
// island's velocity is v + (+0, +0) (h * invMass * (0 + 0)) times 1 / (1 + 0); the centre
// c + h v; the angle stays 0; the disc's box swept from c to the new centre is compared with its
// proxy's fat box, and if it is inside and that box not "huge", the tree is not touched, no pair
// is looked for and there is no contact to solve or time. What changes is the sweep (c0, c), the
// transform, the velocity and the proxy's own box (read by debug drawing only).
// SetTransform(new centre, 0) sets the transform and c as the step does, c0 = c (the next step's
// island sets c0 before reading it), the proxy's box to the new one and, through MoveProxy with
// no displacement, leaves the tree as it is under the same test (its "huge" box, the new box
// grown by 5 extensions, lies inside the step's); it asks for a pair search at the next step,
// which finds an empty move buffer. The checks below keep a margin of 1e-4 m over Box2D's float
// comparisons; a step that fails any takes Box2D's step. World.AloneStepsAreBox2DSteps drives
// every shipped scene both ways.
bool World::step_alone(float h) {
  if (!alone_on_ || !alone_ready_ || proxy_id_ < 0 || b2_->GetContactCount() != 0 ||
      std::bit_cast<std::uint32_t>(h) != std::bit_cast<std::uint32_t>(alone_dt_))
    return false;  // (the step's dt as the last Box2D step's: its m_inv_dt0 is then what it would set)
  const b2Vec2 v = body_->GetLinearVelocity();
  const float vx = v.x + 0.0f, vy = v.y + 0.0f;  // the island's v + h * invMass * (+0): -0 becomes +0
  const float tx = h * vx, ty = h * vy;
  if (!(std::abs(tx) < 1.0f && std::abs(ty) < 1.0f)) return false;  // far below b2_maxTranslation
  const b2Vec2 c0 = body_->GetWorldCenter();
  const b2Vec2 c(c0.x + tx, c0.y + ty);
  if (c.x == 0.0f || c.y == 0.0f) return false;  // SetTransform's centre 0 + p would make a -0 +0
  const b2AABB& fat = b2_->GetContactManager().m_broadPhase.GetFatAABB(proxy_id_);
  const double r = static_cast<float>(scene_.body.radius_m), huge = r + 5.0 * b2_aabbExtension, m = 1e-4;
  const double lx = std::min(c0.x, c.x) - r, ly = std::min(c0.y, c.y) - r;  // the swept box
  const double ux = std::max(c0.x, c.x) + r, uy = std::max(c0.y, c.y) + r;
  if (!(fat.lowerBound.x < lx - m && fat.lowerBound.y < ly - m && fat.upperBound.x > ux + m &&
        fat.upperBound.y > uy + m))
    return false;  // the fat box would be moved
  if (!(c.x - huge < fat.lowerBound.x - m && c.y - huge < fat.lowerBound.y - m &&
        c.x + huge > fat.upperBound.x + m && c.y + huge > fat.upperBound.y + m))
    return false;  // the fat box is "huge" (larger than the new box grown by 5 extensions): shrunk
  body_->SetTransform(c, 0.0f);
  ++alone_steps_;
  return true;
}

void World::step(double dt_s, const MotorCommand& cmd) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) throw std::invalid_argument("world: step needs a finite dt > 0");
  if (!std::isfinite(cmd.heading_rad))
    throw NonFiniteState("world: non-finite motor command heading at t = " + std::to_string(t_s_) + " s");
  // Turn first (at most turn_rate * dt), then drive at the speed the remaining error allows.
  double speed = 0.0;
  if (cmd.rotate || cmd.translate) {
    const double err = wrap_pi(cmd.heading_rad - pose_.heading_rad);
    const double max_turn = scene_.body.turn_rate_rad_s * dt_s;
    double turn = std::abs(err) <= max_turn ? err : std::copysign(max_turn, err);
    // Turning in place (target 90 deg or more away) keeps the side it started on until the
    // target is within 90 deg: a command flickering between two far-apart headings (two drives
    // of similar salience, each on either side) would otherwise make the animat turn back and
    // forth on the spot for ever at 10 deg/s (measured in exp1 before this rule).
    if (turn_commit_ && std::abs(err) > 0.5 * kPi) {
      if (turn_side_ == 0) turn_side_ = err > 0 ? 1 : -1;
      turn = turn_side_ * max_turn;
    } else {
      turn_side_ = 0;
    }
    pose_.heading_rad = wrap_pi(pose_.heading_rad + turn);
    if (cmd.translate) speed = scene_.body.speed_mps * std::max(0.0, std::cos(err - turn));
  }
  last_speed_mps_ = speed;
  const Vec2 v = speed * unit(pose_.heading_rad);
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(v.x), static_cast<float>(v.y)));
  if (!step_alone(static_cast<float>(dt_s))) {
    b2_->Step(static_cast<float>(dt_s), 8, 3);
    alone_dt_ = static_cast<float>(dt_s), alone_ready_ = true;
  }
  const b2Vec2 p = body_->GetPosition();
  const Vec2 np{p.x, p.y};
  if (!std::isfinite(np.x) || !std::isfinite(np.y))
    throw NonFiniteState("world: non-finite animat position at t = " + std::to_string(t_s_) + " s");
  distance_m_ += norm(np - position());
  pose_.x_m = np.x;
  pose_.y_m = np.y;
  t_s_ += dt_s;

  bool touching = false;
  for (b2ContactEdge* ce = body_->GetContactList(); ce; ce = ce->next) touching = touching || ce->contact->IsTouching();
  contact_duration_s_ = touching ? (in_contact_ ? contact_duration_s_ + dt_s : dt_s) : 0.0;
  in_contact_ = touching;
  update_resource_states(false);
}

void World::set_pose(const Pose& p) {
  pose_ = p;
  pose_.heading_rad = wrap_pi(p.heading_rad);
  body_->SetTransform(b2Vec2(static_cast<float>(p.x_m), static_cast<float>(p.y_m)), 0.0f);
  body_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  alone_ready_ = false;  // the next step is Box2D's (SetTransform may have moved the proxy)
  // The pose stays exactly as given (senses at a pose are exact); Box2D holds it in float
  // and the next step continues from there.
  in_contact_ = false;
  contact_duration_s_ = 0.0;
}

void World::update_resource_states(bool force_rebuild) {
  bool changed = force_rebuild;
  for (auto& r : resources_) {
    const bool in_phase = phase_ == Phase::Mapping ? r.spec.present_mapping : r.spec.present_test;
    ResourceState s;
    // A nanosecond of slack so that ten steps of 0.1 s reach an appearance time of 1 s.
    const double t = t_s_ + 1e-9;
    if (r.removed || !in_phase || t < r.spec.appear_s || t >= r.spec.disappear_s)
      s = ResourceState::Absent;
    else if (r.remaining <= 0.0)
      s = ResourceState::Exhausted;
    else
      s = ResourceState::Present;
    changed = changed || s != r.state;
    r.state = s;
  }
  if (changed) rebuild_visual();
}

void World::rebuild_visual() {
  visual_.clear();
  for (const auto& w : scene_.walls) visual_.push_back({w.a, w.b, w.gray, -1});
  for (std::size_t i = 0; i < resources_.size(); ++i) {
    const auto& r = resources_[i];
    if (r.state != ResourceState::Present) continue;
    const double h = r.spec.size_m / 2;
    const Vec2 c = r.spec.centre;
    const Vec2 q[4] = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
    const int g = resource_gray(r.spec.type);
    for (int e = 0; e < 4; ++e) visual_.push_back({q[e], q[(e + 1) % 4], g, static_cast<int>(i)});
  }
  ++visual_version_;
}

int World::usable_resource(ResourceType t) const {
  int best = -1;
  double best_d = scene_.sensors.usable_distance_m;
  const Vec2 p = position();
  for (std::size_t i = 0; i < resources_.size(); ++i) {
    const auto& r = resources_[i];
    if (r.state != ResourceState::Present || r.spec.type != t) continue;
    const double d = norm(r.spec.centre - p);
    if (!(d < best_d)) continue;
    bool blocked = false;
    for (const auto& w : scene_.walls) blocked = blocked || segments_intersect(p, r.spec.centre, w.a, w.b);
    if (blocked) continue;
    best = static_cast<int>(i);
    best_d = d;
  }
  return best;
}

double World::consume(int i, double amount) {
  auto& r = resources_.at(static_cast<std::size_t>(i));
  if (r.state != ResourceState::Present || !(amount > 0)) return 0.0;
  const double taken = std::min(amount, r.remaining);
  r.remaining -= taken;
  update_resource_states(false);
  return taken;
}

void World::set_removed(int i, bool removed) {
  resources_.at(static_cast<std::size_t>(i)).removed = removed;
  update_resource_states(false);
}

void World::move_resource(int i, Vec2 centre) {
  resources_.at(static_cast<std::size_t>(i)).spec.centre = centre;
  update_resource_states(true);
}

int World::add_resource(const ResourceSpec& spec) {
  if (spec.label.empty()) throw std::invalid_argument("world: a new resource needs a label");
  if (resource_index(spec.label) >= 0) throw std::invalid_argument("world: a resource labelled '" + spec.label + "' exists already");
  if (!(spec.size_m > 0) || !(spec.capacity > 0) || !std::isfinite(spec.centre.x) || !std::isfinite(spec.centre.y))
    throw std::invalid_argument("world: a new resource needs a finite centre, a size > 0 and a capacity > 0");
  Resource r;
  r.spec = spec;
  r.remaining = spec.capacity;
  resources_.push_back(r);
  update_resource_states(true);
  return static_cast<int>(resources_.size()) - 1;
}

int World::resource_index(const std::string& label) const {
  for (std::size_t i = 0; i < resources_.size(); ++i)
    if (resources_[i].spec.label == label) return static_cast<int>(i);
  return -1;
}

int step_metabolism(World& w, Metabolism& m, double dt_s, ConsummatoryAct act) {
  int used = -1;
  if (act == ConsummatoryAct::ReloadEp) used = w.usable_resource(ResourceType::Ep);
  if (act == ConsummatoryAct::ReloadE) used = w.usable_resource(ResourceType::E);
  const double available = used >= 0 ? w.resources()[static_cast<std::size_t>(used)].remaining : 0.0;
  const double taken = m.step(dt_s, act, used >= 0, available);
  if (used >= 0 && taken > 0) w.consume(used, taken);
  return used;
}

}  // namespace animat::world
