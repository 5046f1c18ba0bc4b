# Every tests/<module>_test.cpp is one GoogleTest binary linked with every project library.
include(GoogleTest)
file(GLOB ANIMAT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${ANIMAT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE animat_libs GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ANIMAT_SOURCE_DIR="${ANIMAT_SOURCE_DIR}" ANIMAT_BINARY="$<TARGET_FILE:animat>")
  add_dependencies(${name} animat)  # end-to-end tests run the binary
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endforeach()

if(ANIMAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
