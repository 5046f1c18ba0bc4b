# The reproduction report: Cairo figures (PNG + SVG + CSV), report.md and index.html.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ANIMAT_CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(animat_report STATIC chart.cpp figures.cpp criteria.cpp report.cpp)
target_link_libraries(animat_report PUBLIC animat_sim PkgConfig::ANIMAT_CAIRO)
