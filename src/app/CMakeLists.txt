add_executable(animat main.cpp cmd_bg.cpp)
target_link_libraries(animat PRIVATE animat_bg CLI11::CLI11)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
