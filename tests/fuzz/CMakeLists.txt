# tests/fuzz: the libFuzzer harness of the eq. 14 controller and the loop (fuzz_eq14.cpp) and
# its corpus of interesting inputs (corpus/). Added by tests/CMakeLists.txt.
#
# Always (any compiler, any build type, also the asan preset):
#   fuzz_eq14_replay      the harness with a plain main() (replay_main.cpp); the ctest
#                         fuzz_eq14_corpus replays every file of corpus/ once.
#
# With -DHOSM_BUILD_FUZZ=ON (clang only; the `fuzz` preset):
#   fuzz_eq14             the libFuzzer binary, -fsanitize=fuzzer,address,undefined;
#   fuzz_smoke            target: fuzzes for HOSM_FUZZ_SECONDS (default 60) starting from
#                         corpus/, writing new inputs to <build>/fuzz-corpus (never into the
#                         source tree). This is what .ci/run does:
#                           cmake --workflow --preset fuzz
#
# A long run (e.g. one hour on both cores), from the top of the source tree:
#   cmake --preset fuzz && cmake --build --preset fuzz
#   mkdir -p build/fuzz/fuzz-corpus
#   build/fuzz/tests/fuzz/fuzz_eq14 -max_total_time=3600 -jobs=2 -workers=2 \
#       build/fuzz/fuzz-corpus tests/fuzz/corpus
# and, to keep what it found, merge it into the corpus (only inputs with new coverage):
#   build/fuzz/tests/fuzz/fuzz_eq14 -merge=1 -use_counters=0 tests/fuzz/corpus build/fuzz/fuzz-corpus
# A crash leaves crash-<sha1> in the working directory; replay it with
#   build/fuzz/tests/fuzz/fuzz_eq14 crash-<sha1>
# and add it to corpus/ once fixed.

option(HOSM_BUILD_FUZZ "Build the libFuzzer harness tests/fuzz/fuzz_eq14 (clang only)" OFF)
set(HOSM_FUZZ_SECONDS 60 CACHE STRING "Duration of the fuzz_smoke target's run [s]")

set(hosm_fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

add_executable(fuzz_eq14_replay fuzz_eq14.cpp replay_main.cpp)
target_link_libraries(fuzz_eq14_replay PRIVATE hosm_experiments)
hosm_target_warnings(fuzz_eq14_replay)
add_test(NAME fuzz_eq14_corpus COMMAND fuzz_eq14_replay "${hosm_fuzz_corpus}")
set_tests_properties(fuzz_eq14_corpus PROPERTIES LABELS fuzz)

if(HOSM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR
      "HOSM_BUILD_FUZZ needs clang with libFuzzer (e.g. Debian clang-14 and libclang-rt-14-dev); "
      "CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}. Use the `fuzz` preset.")
  endif()
  set(hosm_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_executable(fuzz_eq14 fuzz_eq14.cpp)
  target_link_libraries(fuzz_eq14 PRIVATE hosm_experiments)
  target_compile_options(fuzz_eq14 PRIVATE ${hosm_fuzz_flags})
  target_link_options(fuzz_eq14 PRIVATE ${hosm_fuzz_flags})
  hosm_target_warnings(fuzz_eq14)

  # The corpus, replayed once by the libFuzzer binary itself (no fuzzing, -runs=0).
  add_test(NAME fuzz_eq14_libfuzzer_corpus COMMAND fuzz_eq14 -runs=0 "${hosm_fuzz_corpus}")
  set_tests_properties(fuzz_eq14_libfuzzer_corpus PROPERTIES LABELS fuzz)

  set(hosm_fuzz_work "${PROJECT_BINARY_DIR}/fuzz-corpus")
  add_custom_target(fuzz_smoke
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${hosm_fuzz_work}"
    COMMAND fuzz_eq14 -max_total_time=${HOSM_FUZZ_SECONDS} -print_final_stats=1
            "-artifact_prefix=${PROJECT_BINARY_DIR}/"
            "${hosm_fuzz_work}" "${hosm_fuzz_corpus}"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
    USES_TERMINAL
    VERBATIM
    COMMENT "Fuzzing fuzz_eq14 for ${HOSM_FUZZ_SECONDS} s (new inputs in ${hosm_fuzz_work})")
endif()
