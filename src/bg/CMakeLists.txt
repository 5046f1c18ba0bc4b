add_library(animat_bg STATIC gpr.cpp readout.cpp presets.cpp schedule.cpp trace.cpp)
target_link_libraries(animat_bg PUBLIC animat_core)
# The step has an AVX-512 copy, and AVX-512 has FMA: never contract a * b + c into one rounding,
# so that every copy gives the baseline's bits (gpr.cpp).
target_compile_options(animat_bg PRIVATE -ffp-contract=off)
