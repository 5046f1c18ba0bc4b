# The `animat` command: main.cpp plus one cmd_*.cpp per subcommand (each registers itself).
file(GLOB ANIMAT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(animat ${ANIMAT_APP_SOURCES})
target_link_libraries(animat PRIVATE animat_libs CLI11::CLI11)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
