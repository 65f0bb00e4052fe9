# The kd-tree library: C++ standard library only, no third-party includes.
file(GLOB KDTREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(kdtree STATIC ${KDTREE_SOURCES})
target_include_directories(kdtree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kdtree PUBLIC Threads::Threads)
kdtrace_warnings(kdtree)
