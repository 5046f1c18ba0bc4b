add_library(animat_sim STATIC statistics.cpp)
target_link_libraries(animat_sim PUBLIC animat_control)
