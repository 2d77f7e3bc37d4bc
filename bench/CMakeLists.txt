# hosm benchmarks: all bench/*.cpp form one executable, hosm_bench. Its main()
# is bench/main.cpp (google-benchmark's own, with 10 repetitions as the default,
# so the benchmark names carry no "/repeats:10"); the other .cpp files contain
# only benchmark registrations and must not define main().
#
#   cmake --workflow --preset bench      (or: cmake --build --preset bench-run)
#
# bench_run writes every repetition plus the aggregates (mean, median,
# stddev, and whatever custom statistics such as the worst case the
# benchmarks register) to <build>/bench.json.

file(GLOB hosm_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT hosm_bench_sources)
  message(STATUS "hosm: no bench/*.cpp yet, not creating hosm_bench and bench_run")
  return()
endif()
list(SORT hosm_bench_sources)

add_executable(hosm_bench ${hosm_bench_sources})
target_link_libraries(hosm_bench PRIVATE hosm_experiments benchmark::benchmark)
hosm_target_warnings(hosm_bench)

# Benchmarks are measured at -O2 whatever the build type: the last -O flag
# wins, so this overrides Release's -O3 as well as an accidental Debug build.
# Portable code by default; -march=native only on request, since its numbers
# are not comparable across machines.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT CMAKE_CXX_COMPILER_FRONTEND_VARIANT STREQUAL "MSVC")
  target_compile_options(hosm_bench PRIVATE -O2)
  if(HOSM_BENCH_NATIVE)
    target_compile_options(hosm_bench PRIVATE -march=native)
  endif()
endif() # MSVC: Release is already /O2 (and /O2 clashes with Debug's /RTC1)
if(NOT CMAKE_CONFIGURATION_TYPES AND NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING
    "hosm: benchmarks configured with CMAKE_BUILD_TYPE='${CMAKE_BUILD_TYPE}'; "
    "use Release (the `bench` preset) so that NDEBUG is set")
endif()

set(HOSM_BENCH_JSON "${PROJECT_BINARY_DIR}/bench.json")

# After the run, bench/check_ratios.py (standard library only) prints the two
# zero-overhead ratios and the per-channel scaling from the JSON and fails the
# target when a bound is missed. Random interleaving spreads each benchmark's
# repetitions over the whole run, so that a drifting machine load hits the
# library and its hand-written baseline alike.
find_package(Python3 COMPONENTS Interpreter QUIET)
set(hosm_bench_check "")
if(Python3_Interpreter_FOUND)
  set(hosm_bench_check
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_ratios.py" "${HOSM_BENCH_JSON}")
else()
  message(STATUS "hosm: no Python 3 interpreter, bench_run will not check the ratios")
endif()

add_custom_target(bench_run
  COMMAND hosm_bench
    --benchmark_repetitions=10
    --benchmark_enable_random_interleaving=true
    --benchmark_report_aggregates_only=false
    "--benchmark_out=${HOSM_BENCH_JSON}"
    --benchmark_out_format=json
  COMMAND "${CMAKE_COMMAND}" -E echo "bench_run: results in ${HOSM_BENCH_JSON}"
  ${hosm_bench_check}
  USES_TERMINAL
  VERBATIM
  COMMENT "Running hosm_bench")
