# The `animat` command: main.cpp plus one cmd_*.cpp per subcommand (each registers itself),
# linked with the model alone (ANIMAT_MODEL_FOLDERS), and the render module animat_gfx.so that
# the commands which draw load with dlopen (app/gfx.hpp): gfx/*.cpp, animat_render and
# animat_report, and the render stack's shared libraries. The module takes the model's
# functions from the executable, so the executable links the model libraries whole (a function
# only the module calls is there too) and exports its symbols.
file(GLOB ANIMAT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(animat ${ANIMAT_APP_SOURCES})
# (The archives whole, as files, first; the targets after them for their usage requirements and
# the libraries they link. CMake's WHOLE_ARCHIVE feature refuses a library also linked without it.)
set(ANIMAT_MODEL_ARCHIVES)
foreach(dir ${ANIMAT_MODEL_FOLDERS})
  list(APPEND ANIMAT_MODEL_ARCHIVES $<TARGET_FILE:animat_${dir}>)
endforeach()
target_link_libraries(animat PRIVATE -Wl,--whole-archive ${ANIMAT_MODEL_ARCHIVES} -Wl,--no-whole-archive
                      animat_sim CLI11::CLI11 ${CMAKE_DL_LIBS})
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} ENABLE_EXPORTS ON)
# The third-party headers every command parses (CLI11 through commands.hpp, nlohmann/json and
# Eigen through the model's headers), precompiled once for the target's sources. The module's
# sources below have their own (they are compiled position-independent).
set(ANIMAT_APP_PCH <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>
    <algorithm> <cmath> <filesystem> <functional> <memory> <optional> <string> <vector>)
target_precompile_headers(animat PRIVATE ${ANIMAT_APP_PCH})

# The module's own sources, compiled with the headers of everything they include; linked below
# with no model library (those symbols stay undefined until dlopen binds them to the executable's).
file(GLOB ANIMAT_GFX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gfx/*.cpp)
add_library(animat_gfx_objects OBJECT ${ANIMAT_GFX_SOURCES})
target_link_libraries(animat_gfx_objects PRIVATE animat_render animat_report CLI11::CLI11)
set_target_properties(animat_gfx_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_precompile_headers(animat_gfx_objects PRIVATE ${ANIMAT_APP_PCH})
add_library(animat_gfx MODULE $<TARGET_OBJECTS:animat_gfx_objects>)
target_link_libraries(animat_gfx PRIVATE $<TARGET_FILE:animat_render> $<TARGET_FILE:animat_report>
                      PkgConfig::ANIMAT_GFX PkgConfig::ANIMAT_AV
                      PkgConfig::ANIMAT_GLFW PkgConfig::ANIMAT_CAIRO animat_warnings Threads::Threads)
add_dependencies(animat_gfx animat_render animat_report)
set_target_properties(animat_gfx PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(animat animat_gfx)  # building `animat` builds the module beside it
