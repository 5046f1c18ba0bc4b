// The events a tick reports (sim::SimEvent), named once. events.csv writes these names, a scene
// caption's `on` is one of them (world/scene.cpp checks it), and the renderer's caption track
// and pacing match on the kind, never on the text.
#pragma once
#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace animat {

enum class EventKind {
  ReloadStart,        // a dorsal act starts (detail: ReloadE / ReloadEp)
  ReloadStop,         // the dorsal act stops (detail: the act)
  ResourceReached,    // a resource became usable (detail: its label)
  Death,              // E reached 0
  ResourceAppeared,   // a resource's state changed to present (detail: its label)
  ResourceRemoved,    // ... to absent
  ResourceExhausted,  // ... to exhausted
  NodeCreated,        // the map grew (detail: the new node's index)
};

inline constexpr std::array<std::pair<EventKind, std::string_view>, 8> kEventNames{{
    {EventKind::ReloadStart, "reload_start"},
    {EventKind::ReloadStop, "reload_stop"},
    {EventKind::ResourceReached, "resource_reached"},
    {EventKind::Death, "death"},
    {EventKind::ResourceAppeared, "resource_appeared"},
    {EventKind::ResourceRemoved, "resource_removed"},
    {EventKind::ResourceExhausted, "resource_exhausted"},
    {EventKind::NodeCreated, "node_created"},
}};

constexpr std::string_view event_name(EventKind k) {
  for (const auto& [kind, name] : kEventNames)
    if (kind == k) return name;
  return "?";
}

constexpr std::optional<EventKind> event_kind(std::string_view name) {
  for (const auto& [kind, name_of_kind] : kEventNames)
    if (name_of_kind == name) return kind;
  return std::nullopt;
}

}  // namespace animat
