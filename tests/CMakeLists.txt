find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find the team's assets beside the project root and skip cleanly when they are absent.
set(KDTRACE_ASSETS_DIR "${PROJECT_SOURCE_DIR}/../shared/assets")
set(KDTRACE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(kdtrace_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE KDTRACE_ASSETS_DIR="${KDTRACE_ASSETS_DIR}"
                                             KDTRACE_TEST_DATA_DIR="${KDTRACE_TEST_DATA_DIR}"
                                             KDTRACE_CLI="$<TARGET_FILE:kdtrace>")
  # Tests of the engine's own pieces include its private headers as "stage/name.h".
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/engine/src)
  kdtrace_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

kdtrace_test_binary(kdtree_tests kdtree kdtree)
# Unit tests of the build's own pieces (the event sort) include its private headers.
target_include_directories(kdtree_tests PRIVATE ${PROJECT_SOURCE_DIR}/kdtree/src)
kdtrace_test_binary(engine_tests engine kdtrace_engine)
kdtrace_test_binary(cli_tests cli kdtrace_engine)
if(TARGET cli_tests)
  add_dependencies(cli_tests kdtrace)
endif()

# Exact-arithmetic oracle tests (CGAL lives only here).
find_package(CGAL 5.5 QUIET)
if(CGAL_FOUND)
  kdtrace_test_binary(oracle_tests oracle kdtrace_engine CGAL::CGAL)
else()
  message(STATUS "CGAL not found: the exact oracle tests are skipped")
endif()
