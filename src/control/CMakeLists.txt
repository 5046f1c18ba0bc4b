add_library(animat_control STATIC motivations.cpp saliences.cpp)
target_link_libraries(animat_control PUBLIC animat_bg animat_animat)  # saliences read animat/perception.hpp
# The ventral terms' square roots without errno (never read): GCC then computes them two at a
# time (sqrtpd); each is the same correctly rounded square root.
set_source_files_properties(saliences.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
