# animat: Girard et al. (2005) basal-ganglia action selection + navigation simulator.
cmake_minimum_required(VERSION 3.22)
project(animat VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ANIMAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANIMAT_BUILD_TESTS "Build GoogleTest tests" ON)
option(ANIMAT_BUILD_BENCH "Build Google Benchmark benchmarks" ON)

# Warnings apply to our own targets only (an interface library every target links).
add_library(animat_warnings INTERFACE)
target_compile_options(animat_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ANIMAT_SANITIZE)
  target_compile_options(animat_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(animat_warnings INTERFACE -fsanitize=address,undefined)
endif()

# ---- Dependencies: Debian packages only (tools/setup.sh installs them) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

set(ANIMAT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)

if(ANIMAT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
