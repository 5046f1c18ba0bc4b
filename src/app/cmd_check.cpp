// `animat check SCENE`: validates a scene file (world/scene.hpp) and prints a short summary.
// A bad scene is one line "animat: error: FILE: key.path: what was expected", exit code 2.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "world/free_space.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

namespace animat::app {

namespace {

void add_check_command(CLI::App& app, Action& run) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scene file and print a summary");
  sub->add_option("scene", *path, "scene JSON file (see scenes/README.md)")->required();
  sub->callback([path, &run] { run = [path]() {
    const world::Scene s = world::load_scene(*path);
    const world::World w(s);  // builds the Box2D world too: proves the scene is usable
    // Shortest path from the start to where each resource becomes usable (5 cm grid).
    const world::FreeSpace fs(s);
    const auto from_start = fs.distances_from({s.start.x_m, s.start.y_m});
    auto path_to = [&](const world::ResourceSpec& r) {
      double best = 1e300;
      for (int i = 0; i < fs.cells(); ++i) {
        if (!fs.free(i)) continue;
        const world::Vec2 c = fs.centre_of(i);
        if (world::norm(c - r.centre) >= s.sensors.usable_distance_m) continue;
        bool blocked = false;
        for (const auto& wl : s.walls) blocked = blocked || world::segments_intersect(c, r.centre, wl.a, wl.b);
        if (!blocked) best = std::min(best, from_start[static_cast<std::size_t>(i)]);
      }
      return best;
    };
    std::printf("scene %s (%s): valid\n", s.name.c_str(), s.file.c_str());
    std::printf("  arena %g x %g m, %zu wall segments\n", s.width_m, s.height_m, s.walls.size());
    for (const auto& r : w.resources()) {
      std::printf("  resource %-4s %-3s at (%.2f, %.2f) m, %g m square", r.spec.label.c_str(),
                  world::resource_type_name(r.spec.type), r.spec.centre.x, r.spec.centre.y, r.spec.size_m);
      if (!r.spec.present_mapping) std::printf(", absent while mapping");
      if (!r.spec.present_test) std::printf(", absent in tests");
      if (r.spec.appear_s > 0) std::printf(", appears at %g s", r.spec.appear_s);
      if (r.spec.disappear_s < 1e300) std::printf(", removed at %g s", r.spec.disappear_s);
      if (r.spec.capacity < 1e300) std::printf(", capacity %g", r.spec.capacity);
      const double d = path_to(r.spec);
      if (d < 1e300)
        std::printf(", usable %.1f m from the start\n", d);
      else
        std::printf(", NOT REACHABLE from the start\n");
    }
    std::printf("  start (%.2f, %.2f) m heading %g deg; E %g, E_P %g, fear %g\n", s.start.x_m, s.start.y_m,
                world::rad_to_deg(s.start.heading_rad), s.initial.E, s.initial.Ep, s.initial.fear);
    std::printf("  saliences %s", s.saliences.preset.c_str());
    if (s.saliences.w_plan) std::printf(", w_plan %g", *s.saliences.w_plan);
    if (s.saliences.w_taxon_ep) std::printf(", w_taxon_ep %g", *s.saliences.w_taxon_ep);
    std::printf("; bg preset %s; seed %llu; noise %s\n", s.bg_preset.c_str(), static_cast<unsigned long long>(s.seed),
                s.noise.enabled ? "on" : "off");
    if (!s.protocol.experiment.empty())
      std::printf("  protocol %s: %d runs, stop on %s, cap %g s, mapping %g s, %zu rows\n", s.protocol.experiment.c_str(),
                  s.protocol.runs, world::stop_on_name(s.protocol.stop_on), s.protocol.max_duration_s, s.protocol.mapping_duration_s,
                  s.protocol.rows.size());
    if (!s.captions.empty()) {
      double first = s.captions[0].t_s, last = 0;
      for (const auto& c : s.captions) first = std::min(first, c.t_s), last = std::max(last, c.t_s + c.duration_s);
      std::printf("  %zu captions from t = %g s to %g s\n", s.captions.size(), first, last);
    }
    return 0;
  }; });
}

const Registrar registrar{"check", add_check_command};

}  // namespace
}  // namespace animat::app
