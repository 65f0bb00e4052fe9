find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)

# Debian 12's OpenImageIO target names /usr/include/opencv4, which nothing installs: drop it.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

# engine/src is laid out by stage (docs/architecture.md); private headers are included as
# "stage/name.h".
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(kdtrace_engine STATIC ${ENGINE_SOURCES})
target_include_directories(kdtrace_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kdtrace_engine
  PUBLIC kdtree glm::glm Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader
          OpenImageIO::OpenImageIO)
target_compile_definitions(kdtrace_engine PUBLIC
  KDTRACE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
kdtrace_warnings(kdtrace_engine)
# Scattered placements must be the same on every platform: no fused multiply-add (scatter.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/scene/scatter.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Embree 3 is optional: `--accel embree` where it is found, refused (exit 2) where not. Only
# geometry/embree_accelerator.cpp sees it.
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_link_libraries(kdtrace_engine PRIVATE embree)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/embree_accelerator.cpp
                              PROPERTIES COMPILE_DEFINITIONS KDTRACE_HAVE_EMBREE=1)
  message(STATUS "Embree ${embree_VERSION} found: --accel embree is available")
endif()

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kdtrace ${CLI_SOURCES})
target_link_libraries(kdtrace PRIVATE kdtrace_engine CLI11::CLI11)
kdtrace_warnings(kdtrace)
set_target_properties(kdtrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_subdirectory(cli/mpi)  # kdtrace-mpi when MPI is found (docs/cluster.md)
