find_package(box2d 2.4 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(animat_world STATIC scene.cpp world.cpp metabolism.cpp free_space.cpp)
target_link_libraries(animat_world PUBLIC animat_core box2d::box2d PRIVATE animat_bg nlohmann_json::nlohmann_json)
