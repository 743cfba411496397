# libFuzzer targets (clang: -DCMAKE_CXX_COMPILER=clang++-14 -DMONOPOD_FUZZ=ON) on the
# parsers of untrusted text: config files, --set assignments, number lists, and the sweep's
# --grid/--random specs and the rows an earlier sweep left (sweep_spec).
# scripts/fuzz.sh runs each for a while on its corpus (tests/fuzz/corpus/NAME/, kept in the
# repository); ctest runs a 10 s smoke of each (label fuzz).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MONOPOD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14, "
                      "got ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(nlohmann_json REQUIRED)
set(MONOPOD_FUZZ_SECONDS 10 CACHE STRING "seconds each fuzz smoke test runs under ctest")
# The CLI's --set parser and the sweep's spec and row readers, compiled once for the targets.
add_library(fuzz_assignments STATIC ${PROJECT_SOURCE_DIR}/apps/monopod/assignments.cpp
                                    ${PROJECT_SOURCE_DIR}/apps/monopod/sweep_spec.cpp)
target_compile_options(fuzz_assignments PRIVATE -fsanitize=fuzzer-no-link ${MONOPOD_SANITIZER_FLAGS})
target_include_directories(fuzz_assignments PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_assignments PUBLIC monopod::monopod)
foreach(name config_file set number_list sweep_spec)
  # NAME.dict: the tokens of the format and the inputs at the parsers' limits (libFuzzer -dict).
  set(dict "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_assignments)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${MONOPOD_SANITIZER_FLAGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE monopod::monopod nlohmann_json::nlohmann_json)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  # The smoke run reads the corpus but writes new inputs to a scratch copy, not the tree.
  add_test(NAME fuzz:${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   $<TARGET_FILE:fuzz_${name}> -max_total_time=${MONOPOD_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048 ${dict}
                   ${CMAKE_BINARY_DIR}/fuzz/corpus_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz:${name} PROPERTIES LABELS fuzz)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz/corpus_${name})
endforeach()
