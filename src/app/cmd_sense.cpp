// `animat sense SCENE --pose X,Y,HEADING_DEG [--noise off] [--seed N] [--phase test|mapping]`:
// prints, as one JSON object, what the animat perceives at that pose (animat/senses.hpp):
//   camera   36 grays, sector k centred on allocentric direction k * 10 deg
//   prox     {"E": [36], "Ep": [36], "DA": [36]}, mprox {"E", "Ep", "DA"}, usable {...}
//   sonar    8 distances (m), sonar k at heading + k * 45 deg
//   compass_deg, and the pose, scene, seed and noise setting it was computed with.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "animat/senses.hpp"
#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "world/free_space.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

namespace animat::app {

namespace {

world::Pose parse_pose(const std::string& text) {
  const auto f = split_csv_line(text);
  const std::string want = "expected X,Y,HEADING_DEG (metres, metres, degrees), got \"" + text + "\"";
  if (f.size() != 3) throw InputError("--pose", want);
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const auto d = parse_finite(f[static_cast<std::size_t>(i)]);
    if (!d) throw InputError("--pose", want);
    v[i] = *d;
  }
  return {v[0], v[1], world::deg_to_rad(v[2])};
}

void array_out(std::string& o, const double* v, int n) {
  o += '[';
  for (int i = 0; i < n; ++i) {
    if (i) o += ", ";
    append_double(o, v[i]);
  }
  o += ']';
}

void add_sense_command(CLI::App& app, Action& run) {
  struct Args {
    std::string scene, pose, noise = "on", phase = "test";
    std::string seed;  // parse_seed (app/run_options.hpp); empty: the scene's
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("sense", "Print as JSON what the animat perceives at a pose");
  sub->add_option("scene", a->scene, "scene JSON file")->required();
  sub->add_option("--pose", a->pose, "X,Y,HEADING_DEG: position (m) and heading (deg, 0 = east, counter-clockwise)")
      ->required();
  sub->add_option("--noise", a->noise, "on | off (off: every sensor reads the truth)")->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the noise streams (default: the scene's)");
  sub->add_option("--phase", a->phase, "test | mapping: which resources are present")->capture_default_str();
  sub->callback([a, &run] {
    run = [a]() {
      if (a->noise != "on" && a->noise != "off") throw InputError("--noise", "expected on or off, got \"" + a->noise + "\"");
      const world::Phase phase = parse_phase(a->phase);
      const world::Scene s = world::load_scene(a->scene);
      const world::Pose pose = parse_pose(a->pose);
      world::check_pose(s, pose, "--pose");
      {
        const world::FreeSpace fs(s);
        const auto d = fs.distances_from({s.start.x_m, s.start.y_m});
        if (!std::isfinite(d[static_cast<std::size_t>(fs.index_of({pose.x_m, pose.y_m}))]))
          throw InputError("--pose", "(" + a->pose + ") is not in the free space reachable from the scene's start "
                                     "(inside an obstacle?)");
      }
      world::World w(s, phase);
      w.set_pose(pose);
      const std::uint64_t seed = a->seed.empty() ? s.seed : parse_seed(a->seed);
      Senses senses(s, seed);
      senses.set_noise(a->noise == "on");
      senses.reset_odometry(w);
      Perception p;
      senses.read(w, p);
      std::string o = "{\n  \"scene\": \"" + s.name + "\",\n  \"pose\": {\"x_m\": ";
      append_double(o, pose.x_m);
      o += ", \"y_m\": ";
      append_double(o, pose.y_m);
      o += ", \"heading_deg\": ";
      append_double(o, world::rad_to_deg(pose.heading_rad));
      o += "},\n  \"noise\": " + std::string(senses.noise() ? "true" : "false") + ",\n  \"seed\": " + std::to_string(seed) +
           ",\n  \"camera\": ";
      array_out(o, p.camera_gray.data(), kCameraSectors);
      o += ",\n  \"prox\": {";
      const char* names[kResourceTypes] = {"E", "Ep", "DA"};
      for (int t = 0; t < kResourceTypes; ++t) {
        o += std::string(t ? ",\n           \"" : "\"") + names[t] + "\": ";
        array_out(o, p.prox[t].data(), kCameraSectors);
      }
      o += "},\n  \"mprox\": {";
      for (int t = 0; t < kResourceTypes; ++t) {
        o += std::string(t ? ", \"" : "\"") + names[t] + "\": ";
        append_double(o, p.mprox[t]);
      }
      o += "},\n  \"usable\": {";
      for (int t = 0; t < kResourceTypes; ++t)
        o += std::string(t ? ", \"" : "\"") + names[t] + "\": " + (p.usable[t] ? "true" : "false");
      o += "},\n  \"sonar\": ";
      array_out(o, p.sonar_m.data(), kSonars);
      o += ",\n  \"compass_deg\": ";
      append_double(o, world::rad_to_deg(p.compass_heading_rad));
      o += "\n}\n";
      std::fputs(o.c_str(), stdout);
      return 0;
    };
  });
}

const Registrar registrar{"sense", add_sense_command};

}  // namespace
}  // namespace animat::app
