#include "render/shaders.hpp"

#include <stdexcept>

namespace animat::render {

const std::string& shader_source(const std::string& name) {
  for (const ShaderSource& s : shader_sources())
    if (s.name == name) return s.text;
  throw std::out_of_range("no embedded shader '" + name + "' (shaders/" + name + ".glsl)");
}

}  // namespace animat::render
