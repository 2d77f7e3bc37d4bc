# ctest examples_figures: the figures are produced and are not blank.
#   cmake -DPAPER_FIGURES=<exe> -DACCURACY_ORDER=<exe> -DPYTHON=<python3 with matplotlib>
#         -DPLOT_SCRIPT=<examples/plot_paper.py> -DCHECK_SCRIPT=<check_figures.py>
#         -DWORK_DIR=<dir> -P run_figures_test.cmake
# Short runs (tf = 2 s; accuracy sweep tf = 0.5 s) keep it fast in a Debug build: the test is
# about the plotting pipeline, the claims are tested in tests/paper/test_scenarios.cpp.
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS PAPER_FIGURES ACCURACY_ORDER PYTHON PLOT_SCRIPT CHECK_SCRIPT WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_figures_test.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(data "${WORK_DIR}/data")
set(figures "${WORK_DIR}/png")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 300)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FAIL: '${ARGN}' exited with '${rc}'\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

run("${PAPER_FIGURES}" --out "${data}" --tf 2)
run("${ACCURACY_ORDER}" --out "${data}" --tf 0.5 --asymptotic-tf 1)
run("${CMAKE_COMMAND}" -E env MPLBACKEND=Agg
  "${PYTHON}" "${PLOT_SCRIPT}" --out "${data}" --figures "${figures}")
run("${PYTHON}" "${CHECK_SCRIPT}" "${figures}")
