# One library per folder; a folder depends only on folders listed before it, and declares the
# libraries whose headers it includes.
set(ANIMAT_MODEL_FOLDERS core bg world animat nav control sim)  # the `animat` executable's (app/)
set(ANIMAT_LIBRARY_FOLDERS ${ANIMAT_MODEL_FOLDERS} render report)  # render, report: in animat_gfx.so
add_library(animat_libs INTERFACE)  # all of them: the benchmarks
foreach(dir ${ANIMAT_LIBRARY_FOLDERS})
  add_subdirectory(${dir})
  target_link_libraries(animat_libs INTERFACE animat_${dir})
endforeach()
add_subdirectory(app)
