find_package(PkgConfig REQUIRED)
pkg_check_modules(ANIMAT_STB REQUIRED IMPORTED_TARGET stb)
add_library(animat_sim STATIC statistics.cpp simulation.cpp runner.cpp traps.cpp paths.cpp experiment.cpp run_log.cpp analysis.cpp paper.cpp document.cpp
            script.cpp session.cpp)
target_link_libraries(animat_sim PUBLIC animat_control animat_nav animat_animat animat_world
                      nlohmann_json::nlohmann_json Threads::Threads PkgConfig::ANIMAT_STB)
