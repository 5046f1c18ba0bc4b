# animat_render: draw list (pure), GL backend (OSMesa / EGL), ImGui overlay, PNG, video, capture.
find_package(PkgConfig REQUIRED)
# GLOBAL: app/ links them into animat_gfx.so as well (in this order: libOSMesa before anything
# of glvnd, gl_api.hpp).
pkg_check_modules(ANIMAT_GFX REQUIRED IMPORTED_TARGET GLOBAL osmesa egl imgui stb)
# The live window (live_view.cpp). GLFW dlopens libGL itself at run time: nothing of glvnd is
# linked, so the OSMesa paths stay as they were (gl_api.hpp).
pkg_check_modules(ANIMAT_GLFW REQUIRED IMPORTED_TARGET GLOBAL glfw3)
pkg_check_modules(ANIMAT_AV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)

# Shaders: shaders/*.glsl embedded into a generated source at build time.
file(GLOB ANIMAT_SHADERS CONFIGURE_DEPENDS ${ANIMAT_SOURCE_DIR}/shaders/*.glsl)
set(ANIMAT_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${ANIMAT_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ANIMAT_SHADERS_CPP} -DSHADER_DIR=${ANIMAT_SOURCE_DIR}/shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${ANIMAT_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl" VERBATIM)

# Dear ImGui's OpenGL3 backend from the sources Debian ships (see imgui_gl.hpp for why the
# prebuilt one in libimgui.a cannot be used). Not our code: compiled without our warnings.
# Looked for under imgui's pkg-config prefix (Debian: share/doc/libimgui-dev/examples/backends);
# set ANIMAT_IMGUI_GL3 to use another copy. No package exports it, so no find module serves.
find_file(ANIMAT_IMGUI_GL3 imgui_impl_opengl3.cpp
  HINTS ${ANIMAT_GFX_imgui_PREFIX}/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
if(NOT ANIMAT_IMGUI_GL3)
  message(FATAL_ERROR "missing imgui_impl_opengl3.cpp under ${ANIMAT_GFX_imgui_PREFIX}/share/doc/libimgui-dev (package libimgui-dev); or set ANIMAT_IMGUI_GL3")
endif()
set_source_files_properties(${ANIMAT_IMGUI_GL3} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-w;-include;${CMAKE_CURRENT_SOURCE_DIR}/imgui_gl_loader.h")

add_library(animat_render STATIC
  draw_list.cpp draw_world.cpp draw_panels.cpp draw_overlay.cpp gl_api.cpp gl_context.cpp gl_renderer.cpp imgui_gl.cpp shaders.cpp live.cpp live_view.cpp
  image.cpp frame_json.cpp video.cpp capture.cpp bg_frame.cpp world_frame.cpp sim_frame.cpp caption_track.cpp pacing.cpp
  ${ANIMAT_SHADERS_CPP} ${ANIMAT_IMGUI_GL3})
set_target_properties(animat_render PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also in animat_gfx.so (app/)
target_include_directories(animat_render PRIVATE ${ANIMAT_GFX_imgui_INCLUDEDIR}/backends)  # imgui_impl_glfw.h
target_link_libraries(animat_render PUBLIC animat_bg animat_world animat_sim nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::ANIMAT_GFX PkgConfig::ANIMAT_AV PkgConfig::ANIMAT_GLFW)
