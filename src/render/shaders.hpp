// The shaders of shaders/*.glsl, embedded at build time (embed_shaders.cmake). Names are the
// file names without ".glsl", e.g. "shape.vert", "line.frag".
#pragma once
#include <string>
#include <vector>

namespace animat::render {

struct ShaderSource {
  std::string name, text;
};
const std::vector<ShaderSource>& shader_sources();
const std::string& shader_source(const std::string& name);  // throws std::out_of_range

}  // namespace animat::render
