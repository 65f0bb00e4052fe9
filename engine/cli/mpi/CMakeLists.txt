# kdtrace-mpi: the renderer as an MPI tile farm (docs/cluster.md). Optional: built when an MPI
# implementation is found (Debian: libopenmpi-dev openmpi-bin), or forced with -DKDTRACE_MPI=ON.
find_package(MPI COMPONENTS CXX QUIET)
option(KDTRACE_MPI "Build kdtrace-mpi, the MPI tile farm" ${MPI_CXX_FOUND})
if(NOT KDTRACE_MPI)
  message(STATUS "MPI not found or KDTRACE_MPI=OFF: kdtrace-mpi is not built")
  return()
endif()
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "KDTRACE_MPI=ON but no MPI C++ found (Debian: libopenmpi-dev openmpi-bin)")
endif()

add_executable(kdtrace-mpi
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tile_farm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../scene_options.cpp)
target_link_libraries(kdtrace-mpi PRIVATE kdtrace_engine CLI11::CLI11 MPI::MPI_CXX)
kdtrace_warnings(kdtrace-mpi)
set_target_properties(kdtrace-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# mpirun -n 4 on this machine equals the single-process render; a rank that cannot read the scene
# ends the job with exit 2. Deferred to the top directory, which enables testing only after it has
# added engine/ (a test added here directly would never reach ctest).
if(KDTRACE_BUILD_TESTS)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    add_test NAME mpi_tile_farm
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/mpi-test.sh ${MPIEXEC_EXECUTABLE}
                     $<TARGET_FILE:kdtrace> $<TARGET_FILE:kdtrace-mpi>)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    set_tests_properties mpi_tile_farm PROPERTIES TIMEOUT 180)
endif()
