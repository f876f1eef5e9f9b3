# libFuzzer targets (tests/fuzz/README.md). Built by the fuzz preset with
# clang++-14; the preset instruments everything with
# -fsanitize=fuzzer-no-link,address,undefined and each target links the
# libFuzzer main. CTest replays every seed corpus once (ctest --preset fuzz).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CRASHSPEED_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

function(crashspeed_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp fuzz_support.h ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE crashspeed_core crashspeed_warnings ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  # Replays the seed corpus (no fuzzing): a quick regression check. libFuzzer
  # writes new inputs into its first directory: a scratch one, not the sources.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch-${name})
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME ${name} COMMAND ${name} -runs=0 -close_fd_mask=3 ${scratch}
           ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()

crashspeed_add_fuzzer(fuzz_value_parse)
crashspeed_add_fuzzer(fuzz_evaluate)
crashspeed_add_fuzzer(fuzz_montecarlo)
# The batch path of crashspeed-cli, in process: its sources are compiled in.
set(cli ${CMAKE_SOURCE_DIR}/app)
crashspeed_add_fuzzer(fuzz_csv
  SOURCES ${cli}/cli_csv.cpp ${cli}/cli_commands.cpp ${cli}/cli_batch.cpp ${cli}/cli_inputs.cpp
          ${cli}/cli_json.cpp ${cli}/cli_montecarlo.cpp
  LIBS crashspeed_casefile Qt6::Core)
target_include_directories(fuzz_csv PRIVATE ${cli})
# The case-file loader: read, save, reopen, compare the canonical hash.
crashspeed_add_fuzzer(fuzz_case_file LIBS crashspeed_casefile Qt6::Core)
