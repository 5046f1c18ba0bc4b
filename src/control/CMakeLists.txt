add_library(animat_control STATIC motivations.cpp saliences.cpp)
target_link_libraries(animat_control PUBLIC animat_bg animat_animat)  # saliences read animat/perception.hpp
