# One benchmark binary (build/animat_bench) from every tests/bench/*_bench.cpp, and
# build/animat_sim_bench from all but the render benchmarks, linked without the render stack:
# callgrind runs it (the render stack's libhwy executes rdtscp, which valgrind 3.19 cannot run).
find_package(benchmark REQUIRED)
file(GLOB ANIMAT_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
set(ANIMAT_SIM_BENCHES ${ANIMAT_BENCHES})
list(FILTER ANIMAT_SIM_BENCHES EXCLUDE REGEX "render_bench\\.cpp$")
foreach(target animat_bench animat_sim_bench)
  if(target STREQUAL animat_bench)
    add_executable(${target} ${ANIMAT_BENCHES})
    target_link_libraries(${target} PRIVATE animat_libs)
  else()
    add_executable(${target} ${ANIMAT_SIM_BENCHES})
    target_link_libraries(${target} PRIVATE animat_sim)
  endif()
  target_link_libraries(${target} PRIVATE benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_definitions(${target} PRIVATE ANIMAT_SOURCE_DIR="${ANIMAT_SOURCE_DIR}")  # benchmarks load scenes/*.json
endforeach()

# A profiling driver linked with the simulation alone (see profile_run.cpp: callgrind).
add_executable(animat_profile profile_run.cpp)
target_link_libraries(animat_profile PRIVATE animat_sim)
set_target_properties(animat_profile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
