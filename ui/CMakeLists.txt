# The interactive viewer. Its GL-free core (state machine, trace job, camera maths) always builds
# and is unit-tested; the window itself needs GLFW, Dear ImGui and libepoxy and is skipped with a
# message when any of them is missing, so that the rest of the project builds without them.

add_library(kdtrace_viewer_core STATIC
  viewer_state.cpp trace_job.cpp orbit_camera.cpp view_projection.cpp live_schedule.cpp
  live_job.cpp mesh_placements.cpp)
target_include_directories(kdtrace_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kdtrace_viewer_core PUBLIC kdtrace_engine)
kdtrace_warnings(kdtrace_viewer_core)

find_package(glfw3 3.3 QUIET)
find_package(PkgConfig QUIET)
find_package(CLI11 QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
endif()

set(missing "")
if(NOT TARGET glfw)
  list(APPEND missing "glfw3 3.3 (libglfw3-dev)")
endif()
if(NOT IMGUI_FOUND)
  list(APPEND missing "imgui (libimgui-dev)")
endif()
if(NOT EPOXY_FOUND)
  list(APPEND missing "epoxy (libepoxy-dev)")
endif()
if(NOT TARGET CLI11::CLI11)
  list(APPEND missing "CLI11")
endif()

if(missing)
  message(STATUS "kdtrace-view: not built, missing ${missing}")
else()
  # The drawing itself (GL only, no window or ImGui), which the GL tests drive offscreen.
  set(VIEWER_GL_SOURCES gl/scene_renderer.cpp gl/gpu_mesh.cpp gl/gl_program.cpp gl/sky_pass.cpp
                        gl/view_compositor.cpp)
  add_library(kdtrace_viewer_gl STATIC ${VIEWER_GL_SOURCES})
  target_include_directories(kdtrace_viewer_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kdtrace_viewer_gl PUBLIC kdtrace_viewer_core PkgConfig::EPOXY)
  kdtrace_warnings(kdtrace_viewer_gl)

  file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
  list(TRANSFORM VIEWER_GL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(REMOVE_ITEM VIEWER_SOURCES ${VIEWER_GL_SOURCES})
  add_executable(kdtrace-view main.cpp ${VIEWER_SOURCES})
  target_include_directories(kdtrace-view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kdtrace-view PRIVATE kdtrace_viewer_gl glfw PkgConfig::IMGUI CLI11::CLI11)
  kdtrace_warnings(kdtrace-view)
  set_target_properties(kdtrace-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

if(KDTRACE_BUILD_TESTS)
  # The top level enables testing only after this directory; our tests need it here already.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VIEWER_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/ui/*.cpp)
  add_executable(viewer_tests ${VIEWER_TEST_SOURCES})
  target_link_libraries(viewer_tests PRIVATE kdtrace_viewer_core GTest::gtest_main)
  # The projection test checks the GL matrices against the tracer's own ray generation.
  target_include_directories(viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  kdtrace_warnings(viewer_tests)
  gtest_discover_tests(viewer_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

  if(TARGET kdtrace_viewer_gl)
    # Offscreen GL tests: a hidden GLFW window, under Xvfb (Mesa llvmpipe) where xvfb-run is found;
    # without a display every test skips. One ctest entry, so that one X server serves them all.
    file(GLOB VIEWER_GL_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/ui/gl/*.cpp)
    add_executable(viewer_gl_tests ${VIEWER_GL_TEST_SOURCES})
    target_link_libraries(viewer_gl_tests PRIVATE kdtrace_viewer_gl glfw GTest::gtest_main)
    target_include_directories(viewer_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src
                                                       ${PROJECT_SOURCE_DIR}/tests/ui/gl)
    kdtrace_warnings(viewer_gl_tests)
    find_program(XVFB_RUN xvfb-run)
    set(gl_launcher "")
    if(XVFB_RUN)
      set(gl_launcher ${XVFB_RUN} -a -s "-screen 0 640x480x24")
    endif()
    add_test(NAME viewer_gl_tests COMMAND ${gl_launcher} $<TARGET_FILE:viewer_gl_tests>)
    set_tests_properties(viewer_gl_tests PROPERTIES TIMEOUT 300
                                                    SKIP_REGULAR_EXPRESSION "no OpenGL context")
    if(KDTRACE_SANITIZE MATCHES "address")
      # Mesa's driver, which libGL loads and unloads, leaves allocations that LeakSanitizer reports
      # from an unloaded module, which no suppression can name; ASan and UBSan still check the
      # test's own code.
      set_property(TEST viewer_gl_tests PROPERTY ENVIRONMENT
                   "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
    endif()

    # The preview's frame time for many instances, instanced against one draw call per copy
    # (docs/viewer.md); a measurement, not a test.
    add_executable(viewer_instancing_bench ${PROJECT_SOURCE_DIR}/tests/ui/gl/bench/instancing_bench.cpp
                                           ${PROJECT_SOURCE_DIR}/tests/ui/gl/offscreen_gl.cpp
                                           ${PROJECT_SOURCE_DIR}/tests/ui/gl/instanced_scene.cpp)
    target_link_libraries(viewer_instancing_bench PRIVATE kdtrace_viewer_gl glfw)
    target_include_directories(viewer_instancing_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src
                                                               ${PROJECT_SOURCE_DIR}/tests/ui/gl)
    kdtrace_warnings(viewer_instancing_bench)
  endif()

  if(TARGET kdtrace-view AND TARGET kdtrace)
    add_test(NAME viewer_e2e
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/viewer-e2e.sh $<TARGET_FILE:kdtrace-view>
                     $<TARGET_FILE:kdtrace> ${PROJECT_SOURCE_DIR})
    set_tests_properties(viewer_e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  endif()
endif()
