# ctest examples_design_gains_cli: the command-line contract of design_gains.
#   cmake -DDESIGN_GAINS=<exe> -P run_design_gains_test.cmake
# Bad input exits with status 2 and prints one line "design_gains: error: ..." naming the
# option or the bound, nothing on stdout; --help exits 0; a good run prints the table and the
# measured-against-predicted lines.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED DESIGN_GAINS)
  message(FATAL_ERROR "run_design_gains_test.cmake: -DDESIGN_GAINS=... is required")
endif()

include("${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake")  # fail(), check_one_line_error()

# expect_usage_error(<text the message must contain> <args>...)
function(expect_usage_error needle)
  execute_process(
    COMMAND "${DESIGN_GAINS}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  set(cmd "design_gains ${ARGN}")
  string(STRIP "${err}" err)
  check_one_line_error(design_gains "${cmd}" "${rc}" 2 "${err}" "${out}" "${needle}" ON)
endfunction()

expect_usage_error("--L1 is required" --L2 1 --T 1e-3)
expect_usage_error("--L2 is required" --L1 1 --T 1e-3)
expect_usage_error("--T is required" --L1 1 --L2 1)
expect_usage_error("--L1 must be > 0" --L1 0 --L2 1 --T 1e-3)
expect_usage_error("--L1 must be > 0" --L1 -2 --L2 1 --T 1e-3)
expect_usage_error("--L2 must be a finite decimal number" --L1 1 --L2 nan --T 1e-3)
expect_usage_error("--L2 must be a finite decimal number" --L1 1 --L2 inf --T 1e-3)
expect_usage_error("--T must be > 0" --L1 1 --L2 1 --T 0)
expect_usage_error("--T must be a finite decimal number" --L1 1 --L2 1 --T 1e-3x)
expect_usage_error("--T must be at most 0.1" --L1 1 --L2 1 --T 5)
expect_usage_error("--mu must be >= 0" --L1 1 --L2 1 --T 1e-3 --mu -1)
expect_usage_error("--L0 must be >= 0" --L1 1 --L2 1 --T 1e-3 --L0 -1)
expect_usage_error("--b-max must be >= --b-min" --L1 1 --L2 1 --T 1e-3 --b-min 2 --b-max 1)
expect_usage_error("--b-min must be > 0" --L1 1 --L2 1 --T 1e-3 --b-min 0)
expect_usage_error("--seed must be an integer" --L1 1 --L2 1 --T 1e-3 --seed 0)
expect_usage_error("--tf must be > 0" --L1 1 --L2 1 --T 1e-3 --tf -1)
expect_usage_error("unknown option '--L3'" --L1 1 --L2 1 --T 1e-3 --L3 1)
expect_usage_error("needs a value" --L1 1 --L2 1 --T)
expect_usage_error("unexpected argument" --L1 1 --L2 1 --T 1e-3 extra)

execute_process(COMMAND "${DESIGN_GAINS}" --help
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "Usage: design_gains")
  fail("'design_gains --help' exited with '${rc}' or printed no usage: ${out}${err}")
endif()

# A good run (short): the table, the bands, measured against predicted.
execute_process(COMMAND "${DESIGN_GAINS}" --L1 2 --L2 3 --T 2e-3 --tf 8 --seed 3
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  fail("'design_gains --L1 2 --L2 3 --T 2e-3 --tf 8 --seed 3' exited with '${rc}': ${err}\n${out}")
endif()
foreach(needle IN ITEMS "rho0 > L1/b_min" "lambda0 > L2/b_min" "Levant 1998" "predicted max |sigma|"
                        "smooth " "super-twisting " "within" "observer converged")
  string(FIND "${out}" "${needle}" at)
  if(at EQUAL -1)
    fail("design_gains output lacks '${needle}':\n${out}")
  endif()
endforeach()
string(FIND "${out}" "FAILS" at)
if(NOT at EQUAL -1)
  fail("design_gains printed a failing condition:\n${out}")
endif()
