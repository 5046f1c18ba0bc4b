# Build-time step: turns shaders/*.glsl into one C++ source with a table of (name, text), so
# the binary needs no shader files at run time while the shaders stay files in the repository.
# Called as: cmake -DOUT=<file.cpp> -DSHADER_DIR=<dir> -P embed_shaders.cmake
file(GLOB SHADERS ${SHADER_DIR}/*.glsl)
list(SORT SHADERS)
set(text "// Generated from shaders/*.glsl by src/render/embed_shaders.cmake: do not edit.\n")
string(APPEND text "#include \"render/shaders.hpp\"\nnamespace animat::render {\n")
string(APPEND text "const std::vector<ShaderSource>& shader_sources() {\n  static const std::vector<ShaderSource> s = {\n")
foreach(f ${SHADERS})
  get_filename_component(name ${f} NAME)
  string(REGEX REPLACE "\\.glsl$" "" name ${name})
  file(READ ${f} body)
  string(APPEND text "    {\"${name}\", R\"glsl(${body})glsl\"},\n")
endforeach()
string(APPEND text "  };\n  return s;\n}\n}  // namespace animat::render\n")
file(WRITE ${OUT}.tmp "${text}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
