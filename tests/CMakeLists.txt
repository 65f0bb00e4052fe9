find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find the team's assets beside the project root and skip cleanly when they are absent; the
# tests on generated meshes (tests/support) run either way. Configure with
# -DKDTRACE_ASSETS_DIR=/nonexistent to see what a fresh clone without ../shared runs.
set(KDTRACE_ASSETS_DIR "${PROJECT_SOURCE_DIR}/../shared/assets"
    CACHE PATH "The team's assets (meshes, glTF, terrain) for the tests that use them")
# The tests on the team's meshes are built only where they are found (reconfigure after adding
# them); the same properties are checked on generated meshes on every clone.
if(EXISTS "${KDTRACE_ASSETS_DIR}/meshes")
  set(KDTRACE_HAVE_ASSETS 1)
else()
  set(KDTRACE_HAVE_ASSETS 0)
  message(STATUS "No ${KDTRACE_ASSETS_DIR}/meshes: the mesh tests run on generated meshes only")
endif()
set(KDTRACE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(kdtrace_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE KDTRACE_ASSETS_DIR="${KDTRACE_ASSETS_DIR}"
                                             KDTRACE_HAVE_ASSETS=${KDTRACE_HAVE_ASSETS}
                                             KDTRACE_TEST_DATA_DIR="${KDTRACE_TEST_DATA_DIR}"
                                             KDTRACE_CLI="$<TARGET_FILE:kdtrace>")
  # Tests of the engine's own pieces include its private headers as "stage/name.h".
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/engine/src)
  kdtrace_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Meshes the tests generate themselves (shared edges and vertex fans without ../shared).
add_library(kdtrace_test_meshes STATIC support/generated_meshes.cpp)
target_include_directories(kdtrace_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(kdtrace_test_meshes PUBLIC kdtree)
kdtrace_warnings(kdtrace_test_meshes)

kdtrace_test_binary(kdtree_tests kdtree kdtree)
# Unit tests of the build's own pieces (the event sort) include its private headers.
target_include_directories(kdtree_tests PRIVATE ${PROJECT_SOURCE_DIR}/kdtree/src)
kdtrace_test_binary(engine_tests engine kdtrace_engine kdtrace_test_meshes)
kdtrace_test_binary(cli_tests cli kdtrace_engine)
if(TARGET cli_tests)
  add_dependencies(cli_tests kdtrace)
endif()

# Exact-arithmetic oracle tests (CGAL lives only here).
find_package(CGAL 5.5 QUIET)
if(CGAL_FOUND)
  kdtrace_test_binary(oracle_tests oracle kdtrace_engine kdtrace_test_meshes CGAL::CGAL)
else()
  message(STATUS "CGAL not found: the exact oracle tests are skipped")
endif()
