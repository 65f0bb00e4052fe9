# libFuzzer targets for the scene loaders (clang only). Configure with KDTRACE_FUZZ=ON and
# KDTRACE_SANITIZE=fuzzer-no-link,address,undefined so that the engine is coverage-instrumented
# too; scripts/fuzz.sh does both and builds only these targets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KDTRACE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

foreach(target fuzz_json_scene fuzz_obj fuzz_gltf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kdtrace_engine)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  kdtrace_warnings(${target})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
