# One benchmark binary (build/animat_bench) from every tests/bench/*_bench.cpp.
find_package(benchmark REQUIRED)
file(GLOB ANIMAT_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(animat_bench ${ANIMAT_BENCHES})
target_link_libraries(animat_bench PRIVATE animat_libs benchmark::benchmark benchmark::benchmark_main)
set_target_properties(animat_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(animat_bench PRIVATE ANIMAT_SOURCE_DIR="${ANIMAT_SOURCE_DIR}")  # benchmarks load scenes/*.json
