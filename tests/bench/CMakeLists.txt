find_package(benchmark REQUIRED)
add_executable(animat_bench bg_bench.cpp)
target_link_libraries(animat_bench PRIVATE animat_bg benchmark::benchmark benchmark::benchmark_main)
set_target_properties(animat_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
