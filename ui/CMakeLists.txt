# The interactive viewer. Its GL-free core (state machine, trace job, camera maths) always builds
# and is unit-tested; the window itself needs GLFW, Dear ImGui and libepoxy and is skipped with a
# message when any of them is missing, so that the rest of the project builds without them.

add_library(kdtrace_viewer_core STATIC
  viewer_state.cpp trace_job.cpp orbit_camera.cpp view_projection.cpp live_schedule.cpp
  live_job.cpp)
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
  file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
  add_executable(kdtrace-view main.cpp ${VIEWER_SOURCES})
  target_include_directories(kdtrace-view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kdtrace-view PRIVATE kdtrace_viewer_core glfw PkgConfig::IMGUI
                                             PkgConfig::EPOXY CLI11::CLI11)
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

  if(TARGET kdtrace-view AND TARGET kdtrace)
    add_test(NAME viewer_e2e
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/viewer-e2e.sh $<TARGET_FILE:kdtrace-view>
                     $<TARGET_FILE:kdtrace> ${PROJECT_SOURCE_DIR})
    set_tests_properties(viewer_e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  endif()
endif()
