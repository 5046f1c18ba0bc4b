add_library(animat_core STATIC errors.cpp csv.cpp units.cpp stop.cpp json_error.cpp)
target_include_directories(animat_core PUBLIC ${ANIMAT_SOURCE_DIR}/src)
target_link_libraries(animat_core PUBLIC animat_warnings Eigen3::Eigen nlohmann_json::nlohmann_json)
