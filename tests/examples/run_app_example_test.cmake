# ctest examples_<app> for the application examples (cascade, dc_motor, two_link_arm): the
# command-line contract, the claims, metrics.csv and the figures, for any one of them.
#   cmake -DPROGRAM=<exe> -DWORK_DIR=<dir> -DMETRICS_HEADER=<exact first line>
#         -DMETRICS_ROWS=<rows after the header> [-DRUN_ARGS=a|b|...]
#         [-DPYTHON=<python3 with matplotlib> -DPLOT_SCRIPT=<plot_*.py>
#          -DCHECK_SCRIPT=<check_figures.py> -DFIGURES=a.png|b.png -DFIGURE_SIZE=WxH]
#         -P run_app_example_test.cmake
# Bad options (an unknown option, a negative or malformed --tf) exit with status 2, print one
# line "<program>: error: ..." on stderr and nothing on stdout, and create no --out. The run
# with RUN_ARGS must exit 0: the program prints its claims PASS/FAIL and exits 1 when one
# fails, so this test fails with the claims in its output. metrics.csv has exactly the header
# and the number of rows given; with PYTHON, the plot script draws FIGURES and
# check_figures.py finds them PNG images of FIGURE_SIZE that are not blank.
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS PROGRAM WORK_DIR METRICS_HEADER METRICS_ROWS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_app_example_test.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" run_args "${RUN_ARGS}")
string(REPLACE "|" ";" figures "${FIGURES}")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
cmake_path(GET PROGRAM FILENAME name)

include("${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake")  # fail(), check_one_line_error()

# bad(<text the message must contain> <args>...)
function(bad needle)
  set(out_dir "${WORK_DIR}/bad")
  file(REMOVE_RECURSE "${out_dir}")
  execute_process(COMMAND "${PROGRAM}" --out "${out_dir}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  string(STRIP "${err}" err)
  set(cmd "${name} ${ARGN}")
  check_one_line_error("${name}" "${cmd}" "${rc}" 2 "${err}" "${out}" "${needle}" ON)
  if(EXISTS "${out_dir}")
    fail("'${cmd}' created its output directory although the options were bad")
  endif()
endfunction()

bad("--bogus" --bogus)
bad("--tf" --tf -1)
bad("--tf must be a finite decimal number, got '1e3x'" --tf 1e3x)
bad("--tf" --tf nan)
bad("unexpected argument" stray)

execute_process(COMMAND "${PROGRAM}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE help TIMEOUT 60)
string(FIND "${help}" "usage: ${name}" at)
if(NOT rc EQUAL 0 OR at EQUAL -1)
  fail("'${name} --help' exited with '${rc}' or lacks 'usage: ${name}': ${help}")
endif()

set(data "${WORK_DIR}/data")
execute_process(COMMAND "${PROGRAM}" --out "${data}" ${run_args}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FAIL: '${name} ${run_args}' exited with '${rc}' (a claim failed?)\n${err}")
endif()
string(FIND "${out}" "FAIL" at)
if(NOT at EQUAL -1)
  fail("'${name}' exited 0 but printed a FAIL")
endif()

file(STRINGS "${data}/metrics.csv" lines)
list(LENGTH lines n)
math(EXPR expected "${METRICS_ROWS} + 1")
if(NOT n EQUAL expected)
  fail("metrics.csv has ${n} lines, expected ${expected}")
endif()
list(GET lines 0 first)
if(NOT first STREQUAL METRICS_HEADER)
  fail("metrics.csv starts with '${first}', expected '${METRICS_HEADER}'")
endif()
list(REMOVE_AT lines 0)
foreach(row IN LISTS lines)
  if(row MATCHES "(nan|inf)")
    fail("metrics.csv row with a non-finite value: '${row}'")
  endif()
endforeach()

if(DEFINED PYTHON AND NOT PYTHON STREQUAL "")
  set(png "${WORK_DIR}/png")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env MPLBACKEND=Agg
      "${PYTHON}" "${PLOT_SCRIPT}" --out "${data}" --figures "${png}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FAIL: ${PLOT_SCRIPT} exited with '${rc}'\n${out}\n${err}")
  endif()
  execute_process(COMMAND "${PYTHON}" "${CHECK_SCRIPT}" "${png}" --size "${FIGURE_SIZE}" ${figures}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    fail("check_figures.py: ${out}${err}")
  endif()
endif()

message(STATUS "run_app_example_test.cmake: ${name} done")
