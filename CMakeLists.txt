cmake_minimum_required(VERSION 3.25)
project(kdtrace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(KDTRACE_BUILD_TESTS "Build the test suite" ON)
option(KDTRACE_BUILD_BENCH "Build the benchmarks" ON)
option(KDTRACE_BUILD_VIEWER "Build the GLFW + ImGui viewer when its libraries are present" ON)
set(KDTRACE_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined or thread")

if(KDTRACE_SANITIZE)
  add_compile_options(-fsanitize=${KDTRACE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${KDTRACE_SANITIZE})
endif()

# Warnings as errors for our own targets only; third-party headers come in as SYSTEM.
function(kdtrace_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

find_package(Threads REQUIRED)
add_subdirectory(kdtree)
add_subdirectory(engine)

if(KDTRACE_BUILD_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()

if(KDTRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KDTRACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
