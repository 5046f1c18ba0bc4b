add_library(animat_animat STATIC senses.cpp reflex.cpp)
target_link_libraries(animat_animat PUBLIC animat_world)
