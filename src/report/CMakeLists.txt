# The reproduction report: Cairo figures (PNG + SVG + CSV), report.md and index.html.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ANIMAT_CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)  # GLOBAL: animat_gfx.so (app/)
add_library(animat_report STATIC chart.cpp figures.cpp criteria.cpp report.cpp)
set_target_properties(animat_report PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also in animat_gfx.so (app/)
target_link_libraries(animat_report PUBLIC animat_sim PkgConfig::ANIMAT_CAIRO)
