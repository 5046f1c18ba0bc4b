# Every tests/<name>.cpp is one GoogleTest binary linked with the library of the module it tests
# (which brings what that library links), not with every library: a world test does not link GL
# or FFmpeg. A new test names its library here. The end-to-end tests run the `animat` binary
# (test_util.hpp's run_animat) and so depend on it as well.
include(GoogleTest)
set(ANIMAT_TEST_LIBS_core_test animat_core)
set(ANIMAT_TEST_LIBS_bg_test animat_bg)
set(ANIMAT_TEST_LIBS_world_test animat_world)
set(ANIMAT_TEST_LIBS_scenes_test animat_world)
set(ANIMAT_TEST_LIBS_animat_test animat_animat)
set(ANIMAT_TEST_LIBS_nav_test animat_nav animat_animat)  # its last tests drive a world through the senses
set(ANIMAT_TEST_LIBS_control_test animat_control)
set(ANIMAT_TEST_LIBS_statistics_test animat_sim)
set(ANIMAT_TEST_LIBS_traps_test animat_sim)
set(ANIMAT_TEST_LIBS_script_test animat_sim)
set(ANIMAT_TEST_LIBS_determinism_test animat_sim)
set(ANIMAT_TEST_LIBS_fuzz_test animat_sim)
set(ANIMAT_TEST_LIBS_sim_test animat_render)  # compares the overlay (render/sim_frame.hpp)
set(ANIMAT_TEST_LIBS_render_test animat_render)
set(ANIMAT_TEST_LIBS_view_test animat_render)
set(ANIMAT_TEST_LIBS_report_test animat_report)
set(ANIMAT_TEST_LIBS_cli_bg_test animat_core)
set(ANIMAT_TEST_LIBS_cli_inputs_test animat_core)
set(ANIMAT_TEST_LIBS_cli_sim_test animat_core)
set(ANIMAT_TEST_LIBS_cli_capture_test animat_render)
set(ANIMAT_TEST_LIBS_cli_render_test animat_render)
set(ANIMAT_TEST_LIBS_cli_stop_test animat_render)
set(ANIMAT_END_TO_END_TESTS animat_test world_test view_test
    cli_bg_test cli_capture_test cli_inputs_test cli_render_test cli_sim_test cli_stop_test)

# One precompiled header for every test binary: the third-party headers most of them parse
# (GoogleTest, nlohmann/json, Eigen), built once by animat_test_pch with the tests' flags and
# definitions and reused by each (REUSE_FROM). Box2D stays out: its headers read B2_SHARED,
# which only the tests linking animat_world define.
set(ANIMAT_TEST_DEFINITIONS ANIMAT_SOURCE_DIR="${ANIMAT_SOURCE_DIR}" ANIMAT_BINARY="$<TARGET_FILE:animat>")
add_library(animat_test_pch OBJECT test_pch.cpp)
target_link_libraries(animat_test_pch PRIVATE animat_core GTest::gtest)
target_compile_definitions(animat_test_pch PRIVATE ${ANIMAT_TEST_DEFINITIONS})
target_precompile_headers(animat_test_pch PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core>
  <algorithm> <cmath> <filesystem> <fstream> <functional> <memory> <optional> <sstream> <string> <vector>)

file(GLOB ANIMAT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${ANIMAT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(NOT DEFINED ANIMAT_TEST_LIBS_${name})
    message(FATAL_ERROR "tests/${name}.cpp: name the library it tests in tests/CMakeLists.txt (ANIMAT_TEST_LIBS_${name})")
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${ANIMAT_TEST_LIBS_${name}} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${ANIMAT_TEST_DEFINITIONS})
  target_precompile_headers(${name} REUSE_FROM animat_test_pch)
  if(name IN_LIST ANIMAT_END_TO_END_TESTS)
    add_dependencies(${name} animat)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endforeach()

if(ANIMAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
