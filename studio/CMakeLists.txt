# The studio (issue 15): `vfd studio`, one window where design, analysis and
# editing are one loop (paper §4).
# - vfd_studio: the document model, actions, undo, files, autosave and the
#   analysis worker. No GL and no GLFW: everything the UI does is tested headless.
# - vfd_studio_gl: the window (GLFW, Dear ImGui, OpenGL 3.3 core). Only the
#   `vfd studio` module links it, so no batch command ever calls glfwInit.
if(NOT VFD_BUILD_STUDIO)
  return()
endif()

add_library(vfd_studio STATIC
  src/action.cpp
  src/analysis_worker.cpp
  src/autosave.cpp
  src/document_file.cpp
  src/history.cpp
  src/mesh_view.cpp
  src/orbit_view.cpp
  src/plane_view.cpp
  src/preview_jobs.cpp
  src/preview_panes.cpp
  src/recent_files.cpp
  src/script.cpp
  src/session.cpp
  src/tools.cpp
)
target_include_directories(vfd_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# vfd_cli for runDesign: the studio analyses a document exactly as `vfd design` does.
target_link_libraries(vfd_studio PUBLIC vfd_core vfd_images vfd_render vfd_cli Threads::Threads)
# The previews run the apps as their commands do (app/paint_run, vfd_hatching, vfd_texsynth).
target_link_libraries(vfd_studio PUBLIC vfd_paint_run vfd_hatching vfd_texsynth)
target_compile_definitions(vfd_studio PRIVATE VFD_STUDIO_SAMPLES_ROOT="${CMAKE_SOURCE_DIR}")
vfd_warnings(vfd_studio)

find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
endif()
# Debian's libimgui-dev ships its platform backends as sources only.
set(VFD_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
if(NOT (glfw3_FOUND AND OpenGL_OpenGL_FOUND AND IMGUI_FOUND
        AND EXISTS ${VFD_IMGUI_BACKENDS}/imgui_impl_glfw.cpp))
  message(WARNING "GLFW, OpenGL or Dear ImGui (with its backend sources) not found: "
                  "`vfd studio` is not built (apt-get install libglfw3-dev libimgui-dev libgl-dev libopengl-dev)")
  return()
endif()

# Third-party code: compiled as is, without the project's warnings.
add_library(vfd_imgui_backends STATIC ${VFD_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
                                      ${VFD_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(vfd_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends
                                                           ${IMGUI_INCLUDE_DIRS})
target_link_libraries(vfd_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::OpenGL
                                                ${CMAKE_DL_LIBS})
# Not written to compile as one unit (the OpenGL 3 backend brings its own loader).
set_target_properties(vfd_imgui_backends PROPERTIES UNITY_BUILD OFF)
# ImGui 1.86's GL loader (imgui_impl_opengl3_loader.h:751) indexes one past its proc
# array, which UBSan reports in the sanitizer build (scripts/sanitize.sh); third-party code is
# exempt from UBSan by name, as third-party leaks are from LeakSanitizer.
target_compile_options(vfd_imgui_backends PRIVATE -fno-sanitize=undefined)

add_library(vfd_studio_gl STATIC
  gl/flow_renderer.cpp
  gl/gl_program.cpp
  gl/mesh_renderer.cpp
  gl/overlay.cpp
  gl/panels.cpp
  gl/preview_window.cpp
  gl/studio_window.cpp
)
target_include_directories(vfd_studio_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vfd_studio_gl PUBLIC vfd_studio PRIVATE vfd_imgui_backends)
vfd_warnings(vfd_studio_gl)
