# One library per folder; a folder depends only on folders listed before it.
# Folders are added when present, so each concern lands on its own.
set(ANIMAT_LIBRARY_FOLDERS core bg world animat nav control sim render report)
add_library(animat_libs INTERFACE)
foreach(dir ${ANIMAT_LIBRARY_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    target_link_libraries(animat_libs INTERFACE animat_${dir})
  endif()
endforeach()
add_subdirectory(app)
