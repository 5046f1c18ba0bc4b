add_library(animat_bg STATIC gpr.cpp readout.cpp presets.cpp schedule.cpp trace.cpp)
target_link_libraries(animat_bg PUBLIC animat_core)
