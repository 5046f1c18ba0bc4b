# One library per folder; a folder depends only on folders listed before it, and declares the
# libraries whose headers it includes.
set(ANIMAT_LIBRARY_FOLDERS core bg world animat nav control sim render report)
add_library(animat_libs INTERFACE)  # all of them: the `animat` command and the benchmarks
foreach(dir ${ANIMAT_LIBRARY_FOLDERS})
  add_subdirectory(${dir})
  target_link_libraries(animat_libs INTERFACE animat_${dir})
endforeach()
add_subdirectory(app)
