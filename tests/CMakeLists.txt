# hosm tests.
#
#   tests/**/test_*.cpp        one Catch2 executable per file, found automatically
#                              (tests/controllers/test_smooth_pi.cpp ->
#                              executable test_controllers_smooth_pi); each
#                              TEST_CASE becomes a ctest named
#                              "<executable>:<test case name>", labelled with
#                              its directory ("controllers"; "unit" for files
#                              directly in tests/). E.g.
#                                ctest --preset test -R '^test_controllers_smooth_pi:'
#                                ctest --preset test -L controllers
#   tests/static/static_*.cpp  compile-only static_assert tests: built as object
#                              libraries, so a failing static_assert fails the
#                              build. No main(), no ctest.
#   tests/consumer/            outside-consumer project, run as the ctests
#                              consumer_find_package and consumer_add_subdirectory.
#   tests/cmake/               test of cmake/install-dependencies.sh (ctest install_dependencies).
#   tests/fuzz/, tests/noexcept/
#                              special builds, skipped by the test_*.cpp glob;
#                              each is added with add_subdirectory() as soon as it
#                              has its own CMakeLists.txt (see the end of this file).
#
# New files are picked up by the next build without re-running cmake by hand
# (file(GLOB ... CONFIGURE_DEPENDS)).

include(Catch) # catch_discover_tests(), from the Catch2 package's module path

# Directories below tests/ that the test_*.cpp glob must not enter.
set(HOSM_SPECIAL_TEST_DIRS consumer fuzz noexcept)

# _hosm_test_target_name(<out-var> <source> <prefix-to-strip>)
# tests/<a>/<b>/<prefix><name>.cpp -> test_<a>_<b>_<name>
function(_hosm_test_target_name out_var source strip_prefix)
  # Always relative to tests/, whichever directory the caller is in.
  cmake_path(ABSOLUTE_PATH source
    BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE
    OUTPUT_VARIABLE abs_source)
  cmake_path(RELATIVE_PATH abs_source
    BASE_DIRECTORY "${HOSM_TESTS_SOURCE_DIR}"
    OUTPUT_VARIABLE rel_source)
  if(rel_source MATCHES "^\\.\\./")
    message(FATAL_ERROR "hosm: test source '${source}' is not under ${HOSM_TESTS_SOURCE_DIR}")
  endif()
  cmake_path(GET rel_source PARENT_PATH rel_dir)
  cmake_path(GET rel_source STEM LAST_ONLY stem)
  string(LENGTH "${strip_prefix}" prefix_length)
  string(SUBSTRING "${stem}" 0 ${prefix_length} stem_prefix)
  if(stem_prefix STREQUAL strip_prefix)
    string(SUBSTRING "${stem}" ${prefix_length} -1 stem)
  endif()

  set(name "test")
  if(NOT rel_dir STREQUAL "")
    string(REPLACE "/" "_" dir_part "${rel_dir}")
    string(APPEND name "_${dir_part}")
  endif()
  string(APPEND name "_${stem}")
  set(${out_var} "${name}" PARENT_SCOPE)
  set(${out_var}_DIR "${rel_dir}" PARENT_SCOPE)
endfunction()

set(HOSM_TESTS_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# HOSM_TEST_PCH: the Catch2 and Eigen headers that most tests include are compiled once, into
# a precompiled header that every test reuses (target hosm_test_pch). It exists for CI time:
# measured on the 2-core CI machine type, per test TU at -O0 it saves 1.2 s of CPU on a small
# test and 3.5 s on a typical law test (the headers alone take 3.5 s to parse). A test that
# must see a macro before Eigen or Catch2 does (test_allocations: EIGEN_RUNTIME_NO_MALLOC), or
# that has its own optimization level (test_paper_accuracy_asymptotic: -O2 in Debug, which the
# precompiled header does not match; -Winvalid-pch makes such a mismatch an error), is listed in
# HOSM_TEST_NO_PCH. Every test still includes what it uses: the asan presets build
# without the PCH, so a missing #include fails there.
option(HOSM_TEST_PCH "Precompile the Catch2 and Eigen headers once for all tests" ON)
set(HOSM_TEST_NO_PCH "sim/test_allocations.cpp;paper/test_accuracy_asymptotic.cpp")
if(HOSM_TEST_PCH)
  add_library(hosm_test_pch OBJECT "${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled_headers.cpp")
  target_link_libraries(hosm_test_pch PRIVATE hosm_experiments Catch2::Catch2WithMain)
  target_include_directories(hosm_test_pch PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  hosm_target_warnings(hosm_test_pch)
  target_precompile_headers(hosm_test_pch PRIVATE
    <catch2/catch_test_macros.hpp>
    <catch2/catch_template_test_macros.hpp>
    <catch2/matchers/catch_matchers_exception.hpp>
    <catch2/matchers/catch_matchers_floating_point.hpp>
    <catch2/matchers/catch_matchers_string.hpp>
    <Eigen/Core>)
endif()

# hosm_add_test(<source>)
#
# One Catch2 test executable from one .cpp (path absolute or relative to the
# calling directory, and inside tests/). Links hosm_experiments (hosm::hosm and the paper's
# experiments, experiments/include) and
# Catch2::Catch2WithMain, gets hosm's warnings, and registers every TEST_CASE
# with ctest. The executable name is derived from the path, see above.
function(hosm_add_test source)
  _hosm_test_target_name(name "${source}" "test_")
  if(TARGET "${name}")
    message(FATAL_ERROR
      "hosm: test source '${source}' maps to target '${name}', which already "
      "exists; rename one of the files")
  endif()

  add_executable("${name}" "${source}")
  target_link_libraries("${name}" PRIVATE hosm_experiments Catch2::Catch2WithMain)
  # Shared test helpers: #include "support/approx.hpp" from any test.
  target_include_directories("${name}" PRIVATE "${HOSM_TESTS_SOURCE_DIR}")
  hosm_target_warnings("${name}")
  cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE
    OUTPUT_VARIABLE abs_source)
  cmake_path(RELATIVE_PATH abs_source BASE_DIRECTORY "${HOSM_TESTS_SOURCE_DIR}"
    OUTPUT_VARIABLE rel_source)
  if(HOSM_TEST_PCH AND NOT rel_source IN_LIST HOSM_TEST_NO_PCH)
    target_precompile_headers("${name}" REUSE_FROM hosm_test_pch)
  endif()

  # One label (Catch.cmake cannot pass a list through PROPERTIES): the
  # directory below tests/ ("controllers", "sim_detail"), or "unit" at the top.
  set(label unit)
  if(NOT name_DIR STREQUAL "")
    string(REPLACE "/" "_" label "${name_DIR}")
  endif()
  catch_discover_tests("${name}"
    TEST_PREFIX "${name}:"
    # Listing the tests runs the executable once after the build; a slow
    # (e.g. sanitized, loaded CI) machine needs more than the default 5 s.
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${label}")
endfunction()

# hosm_add_static_test(<source>)
#
# Compile-only test (static_assert on concepts and traits): an OBJECT library,
# part of `all`, so a failing static_assert is a build error.
# tests/static/static_concepts.cpp -> object library test_static_concepts.
function(hosm_add_static_test source)
  _hosm_test_target_name(name "${source}" "static_")
  if(TARGET "${name}")
    message(FATAL_ERROR
      "hosm: static test '${source}' maps to target '${name}', which already "
      "exists; rename one of the files")
  endif()
  add_library("${name}" OBJECT "${source}")
  target_link_libraries("${name}" PRIVATE hosm::hosm)
  target_include_directories("${name}" PRIVATE "${HOSM_TESTS_SOURCE_DIR}")
  hosm_target_warnings("${name}")
endfunction()

# --- Catch2 tests: every tests/**/test_*.cpp outside the special directories
file(GLOB_RECURSE hosm_test_sources CONFIGURE_DEPENDS
  RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(JOIN HOSM_SPECIAL_TEST_DIRS "|" hosm_special_regex)
list(FILTER hosm_test_sources EXCLUDE REGEX "^(${hosm_special_regex})/")
# HOSM_TEST_EXCLUDE: test sources (paths relative to tests/, a ;-list) this build leaves out.
# The cross-aarch64-quick preset of .ci/run uses it for controllers/test_conformance.cpp,
# controllers/test_discrete_lqr.cpp, sim/test_allocations.cpp and the tests of analysis/ and
# design/ (CI time; README "ARM targets"). The first three are among the longest compiles
# (84 s of CPU for the LQR test at -O3 for aarch64). All of them run in every x86-64 build,
# the allocation test also under ASan.
set(HOSM_TEST_EXCLUDE "" CACHE STRING "tests/ sources not to build (paths relative to tests/, ;-separated)")
foreach(hosm_excluded IN LISTS HOSM_TEST_EXCLUDE)
  if(NOT hosm_excluded IN_LIST hosm_test_sources)
    message(FATAL_ERROR "hosm: HOSM_TEST_EXCLUDE names '${hosm_excluded}', which is not a test source under tests/")
  endif()
  list(REMOVE_ITEM hosm_test_sources "${hosm_excluded}")
endforeach()
list(SORT hosm_test_sources)
foreach(hosm_test_source IN LISTS hosm_test_sources)
  hosm_add_test("${hosm_test_source}")
endforeach()

# The asymptotic accuracy-order claims (issue 18) run ~10^7 loop steps per scenario: built
# with -O2 even in Debug, so that the test preset stays affordable (a few seconds each).
if(TARGET test_paper_accuracy_asymptotic)
  target_compile_options(test_paper_accuracy_asymptotic PRIVATE $<$<CONFIG:Debug>:-O2>)
endif()

# --- compile-only static_assert tests
file(GLOB_RECURSE hosm_static_test_sources CONFIGURE_DEPENDS
  RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/static/static_*.cpp")
list(SORT hosm_static_test_sources)
foreach(hosm_test_source IN LISTS hosm_static_test_sources)
  hosm_add_static_test("${hosm_test_source}")
endforeach()

list(LENGTH hosm_test_sources hosm_n_tests)
list(LENGTH hosm_static_test_sources hosm_n_static)
message(STATUS "hosm: ${hosm_n_tests} Catch2 test file(s), ${hosm_n_static} static test file(s)")

# --- outside-consumer tests (tests/consumer): hosm used by a separate project
#
# consumer_find_package     installs this build tree into a prefix inside the
#                           build directory, then builds tests/consumer against
#                           it with find_package(hosm CONFIG REQUIRED).
# consumer_add_subdirectory builds tests/consumer with add_subdirectory() on
#                           this source tree.
# Both use this build's generator, compiler, flags and configuration, and run
# the consumer executable.
set(hosm_consumer_args
  "-DHOSM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "-DHOSM_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
  "-DCONSUMER_GENERATOR=${CMAKE_GENERATOR}"
  "-DCONSUMER_GENERATOR_PLATFORM=${CMAKE_GENERATOR_PLATFORM}"
  "-DCONSUMER_GENERATOR_TOOLSET=${CMAKE_GENERATOR_TOOLSET}"
  "-DCONSUMER_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
  "-DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DCONSUMER_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}"
  "-DCONSUMER_CONFIG=$<CONFIG>"
  "-DCTEST_COMMAND=${CMAKE_CTEST_COMMAND}")
set(hosm_consumer_modes add_subdirectory)
if(HOSM_INSTALL)
  list(PREPEND hosm_consumer_modes find_package)
endif()
foreach(mode IN LISTS hosm_consumer_modes)
  add_test(NAME consumer_${mode}
    COMMAND "${CMAKE_COMMAND}"
      ${hosm_consumer_args}
      "-DMODE=${mode}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${mode}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake")
  set_tests_properties(consumer_${mode} PROPERTIES
    LABELS consumer
    TIMEOUT 600)
endforeach()

# --- the dependency script cmake/install-dependencies.sh, run against stub system commands
# (tests/cmake/test_install_dependencies.sh): idempotence, refusal without root or sudo,
# bookworm-backports taken from the machine's own configured source.
find_program(HOSM_BASH bash)
if(HOSM_BASH)
  add_test(NAME install_dependencies
    COMMAND "${HOSM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/test_install_dependencies.sh"
      "${PROJECT_SOURCE_DIR}/cmake/install-dependencies.sh")
  set_tests_properties(install_dependencies PROPERTIES LABELS cmake TIMEOUT 60)
endif()

# --- special test directories: added once they have a CMakeLists.txt.
# (GLOB CONFIGURE_DEPENDS so that creating the file triggers a re-configure.)
foreach(hosm_special_dir IN ITEMS fuzz noexcept)
  file(GLOB hosm_special_lists CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/${hosm_special_dir}/CMakeLists.txt")
  if(hosm_special_lists)
    add_subdirectory(${hosm_special_dir})
  endif()
endforeach()

# --- docs/equations.md references (tests/docs/): every docs/equations.md#<anchor> cited in
# include/hosm, tests, examples, bench and README.md exists, every header's @file comment cites
# a section, and no reference to the old out-of-tree equations file remains.
# docs_equation_refs_broken_anchor shows the check fails when an anchor is removed.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_equation_refs
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_equation_refs.py"
      --root "${PROJECT_SOURCE_DIR}")
  add_test(NAME docs_equation_refs_broken_anchor
    COMMAND "${CMAKE_COMMAND}"
      "-DPYTHON=${Python3_EXECUTABLE}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/docs/check_equation_refs.py"
      "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/docs"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/docs/run_broken_anchor_test.cmake")
  set_tests_properties(docs_equation_refs docs_equation_refs_broken_anchor PROPERTIES
    LABELS docs
    TIMEOUT 60)
else()
  message(STATUS "hosm: no Python 3 interpreter, docs_equation_refs not added")
endif()

# --- firmware reference (firmware/, the embedded preset): the u the Cortex-M4F firmware is
# compared with must be this host's float result. firmware_reference reruns the paper's
# smooth scenario in float and fails unless firmware/reference_sequence.hpp is exactly what
# it records (regenerate: record_reference --out firmware/reference_sequence.hpp).
add_executable(record_reference "${PROJECT_SOURCE_DIR}/firmware/record_reference.cpp")
target_link_libraries(record_reference PRIVATE hosm_experiments)
hosm_target_warnings(record_reference)
add_test(NAME firmware_reference
  COMMAND record_reference --check "${PROJECT_SOURCE_DIR}/firmware/reference_sequence.hpp")
set_tests_properties(firmware_reference PROPERTIES LABELS firmware)

# --- FMA contraction on aarch64 (cross-aarch64 preset, built with -ffp-contract=off so that
# every bit-for-bit test holds): the one exact-equality test that contraction breaks there,
# Deadbanded's channel kernels against its whole-signal path, built again with GCC's default
# -ffp-contract=fast and checked to agree within the measured bound (README, "ARM targets").
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  set(HOSM_FP_CONTRACT_MAX_ULPS 1024 CACHE STRING
    "ulps by which Deadbanded's channel kernels may differ from its whole-signal path under FMA contraction")
  add_executable(test_fp_contract_deadband controllers/test_deadband.cpp)
  target_link_libraries(test_fp_contract_deadband PRIVATE hosm_experiments Catch2::Catch2WithMain)
  target_include_directories(test_fp_contract_deadband PRIVATE "${HOSM_TESTS_SOURCE_DIR}")
  target_compile_options(test_fp_contract_deadband PRIVATE -ffp-contract=fast)
  target_compile_definitions(test_fp_contract_deadband PRIVATE
    HOSM_TEST_CHANNELWISE_MAX_ULPS=${HOSM_FP_CONTRACT_MAX_ULPS})
  hosm_target_warnings(test_fp_contract_deadband)
  catch_discover_tests(test_fp_contract_deadband
    TEST_SPEC "[channelwise]"
    TEST_PREFIX "test_fp_contract_deadband:"
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS fp_contract)
  # GCC 12 for aarch64 at -O3 reports a write past `raw` in Bytes::real (fuzz_eq14.cpp), a
  # loop over exactly sizeof(S) bytes: a false -Wstringop-overflow, kept off that file there.
  if(TARGET fuzz_eq14_replay AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fuzz_eq14_replay PRIVATE -Wno-stringop-overflow)
  endif()
endif()

# --- fast_math (issue 13): hosm refuses -ffinite-math-only (-ffast-math, -Ofast) with an
# #error, and keeps its NaN policy under -ffast-math -fno-finite-math-only
# (tests/fastmath/run_fast_math_test.cmake; compiles tests/fastmath/fast_math_nan_policy.cpp).
if(NOT MSVC AND NOT CMAKE_CROSSCOMPILING)  # it runs what it builds
  add_test(NAME fast_math
    COMMAND "${CMAKE_COMMAND}"
      "-DCXX=${CMAKE_CXX_COMPILER}"
      "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/fastmath/fast_math_nan_policy.cpp"
      "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fastmath"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/fastmath/run_fast_math_test.cmake")
  set_tests_properties(fast_math PROPERTIES LABELS reliability TIMEOUT 900)
endif()
