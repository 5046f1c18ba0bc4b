add_library(animat_nav STATIC map.cpp navigation.cpp planner.cpp vectors.cpp)
target_link_libraries(animat_nav PUBLIC animat_core animat_animat PRIVATE nlohmann_json::nlohmann_json)  # reads animat/perception.hpp
