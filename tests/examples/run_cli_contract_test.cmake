# ctest examples_cli_contract: the worst-case command-line contract of paper_figures,
# accuracy_order and law_comparison (issue 13).
#   cmake -DPAPER_FIGURES=<exe> -DACCURACY_ORDER=<exe> -DLAW_COMPARISON=<exe> -DWORK_DIR=<dir>
#         -P run_cli_contract_test.cmake
# Exit statuses: 2 bad command line (one line on stderr naming the option, nothing on stdout,
# nothing written, not even --out), 3 I/O error (the path and the OS error named, checked
# before any computation, --out keeps its previous contents), 4 a diverged run (the scenario
# named, nothing written). Numbers are parsed strictly and quoted escaped and truncated. A
# killed run and a failed one leave --out exactly as it was.
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS PAPER_FIGURES ACCURACY_ORDER LAW_COMPARISON WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_cli_contract_test.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(checked 0)

include("${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake")  # fail(), check_one_line_error()

# run_program(<program> <status> <needle> <stdout must be empty: ON/OFF> <out dir> <args>...)
# Runs `program --out <out dir> args...`; checks the status, a single stderr line
# "<name>: error: ...<needle>...", and (when asked) an empty stdout.
function(run_program program status needle quiet out_dir)
  execute_process(
    COMMAND "${program}" --out "${out_dir}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 120)
  cmake_path(GET program FILENAME name)
  string(REPLACE "\n" "\\n" shown_args "${ARGN}")
  set(cmd "${name} ${shown_args}")
  string(REGEX REPLACE "\n$" "" err "${err}")
  check_one_line_error("${name}" "${cmd}" "${rc}" "${status}" "${err}" "${out}" "${needle}"
                       "${quiet}")
  math(EXPR n "${checked} + 1")
  set(checked ${n} PARENT_SCOPE)
endfunction()

# bad(<program> <needle> <args>...): status 2, nothing written, --out not created.
function(bad program needle)
  set(bad_dir "${WORK_DIR}/bad")
  file(REMOVE_RECURSE "${bad_dir}")
  run_program("${program}" 2 "${needle}" ON "${bad_dir}" ${ARGN})
  if(EXISTS "${bad_dir}")
    fail("'${program} ${ARGN}' created its output directory although the options were bad")
  endif()
  set(checked ${checked} PARENT_SCOPE)
endfunction()

# A directory with previous contents, and the check that it still holds exactly them.
function(make_previous dir)
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  file(WRITE "${dir}/metrics.csv" "previous metrics\n")
  file(WRITE "${dir}/accuracy_order.csv" "previous accuracy\n")
  file(WRITE "${dir}/law_comparison.csv" "previous table\n")
endfunction()
function(expect_previous dir what allow_partial)
  file(GLOB entries RELATIVE "${dir}" "${dir}/*" "${dir}/.*")
  list(SORT entries)
  set(kept)
  foreach(e IN LISTS entries)
    if(allow_partial AND e MATCHES "^\\.partial-")
      continue()
    endif()
    list(APPEND kept "${e}")
  endforeach()
  if(NOT kept STREQUAL "accuracy_order.csv;law_comparison.csv;metrics.csv")
    fail("${what}: --out holds '${entries}', expected only its previous three files")
  endif()
  foreach(f IN ITEMS metrics accuracy_order law_comparison)
    file(READ "${dir}/${f}.csv" text)
    if(NOT text MATCHES "^previous")
      fail("${what}: ${f}.csv was changed: '${text}'")
    endif()
  endforeach()
endfunction()

set(P "${PAPER_FIGURES}")
set(A "${ACCURACY_ORDER}")
set(L "${LAW_COMPARISON}")

# --- the cases of the issue -----------------------------------------------------------------
# σ(0) = 3.6 diverges (e^σ): status 4 naming the scenario, nothing left behind.
set(div "${WORK_DIR}/diverged")
file(REMOVE_RECURSE "${div}")
run_program("${P}" 4 "diverged" OFF "${div}" --sigma0 3.6 --tf 1)
if(EXISTS "${div}")
  fail("paper_figures --sigma0 3.6 left its output directory behind")
endif()
make_previous("${div}")
run_program("${P}" 4 "scenario smooth_actuator diverged" OFF "${div}" --sigma0 3.6 --tf 1)
expect_previous("${div}" "paper_figures --sigma0 3.6 into a full --out" OFF)

# Measures' constraints are checked before anything: 4 samples are too few for mean|Δu̇|.
bad("${P}" "--tf must give at least 5 samples" --tf 0.004)
bad("${P}" "--tf must give at least 5 samples" --T 5e-4 --tf 0.002)
# Run-size ceilings instead of minutes of computing.
bad("${P}" "ceiling" --T 1e-6)
bad("${P}" "ceiling" --substeps 1000000)
bad("${P}" "ceiling" --T 1e-5 --tf 200)
bad("${A}" "ceiling" --substeps 100000)
bad("${L}" "--tf/--T give" --tf 1e12)
bad("${L}" "--T must be below 0.01" --T 1 --tf 100)
# One dash pair in the message, not "----tf".
bad("${L}" "error: --tf must be a finite decimal number, got '1e3x'" --tf 1e3x)
bad("${L}" "error: --T must be a finite decimal number" --T 1e-3x)
# A newline inside an argument: one line, the newline escaped.
set(nl "1\n2")
bad("${P}" "got '1\\n2'" --tf "${nl}")
# Strict numbers: no hex, no leading '+', no leading or trailing space.
bad("${P}" "--tf must be a finite decimal number, got '0x10'" --tf 0x10)
bad("${P}" "got '+1'" --tf +1)
bad("${P}" "got ' 1'" --tf " 1")
bad("${P}" "got '1 '" --tf "1 ")
bad("${P}" "--sigma0" --sigma0 0x1p0)
bad("${A}" "--tf" --tf 0x1p5)
bad("${L}" "--tf" --tf +20)

# --out that is a file, or below a file: status 3 naming the path and the OS error, before
# any computation (nothing on stdout).
file(WRITE "${WORK_DIR}/a-file" "not a directory\n")
foreach(program IN ITEMS P A L)
  run_program("${${program}}" 3 "a-file': Not a directory" ON "${WORK_DIR}/a-file" --tf 1)
  run_program("${${program}}" 3 "a-file/sub': Not a directory" ON "${WORK_DIR}/a-file/sub" --tf 1)
endforeach()
file(READ "${WORK_DIR}/a-file" text)
if(NOT text STREQUAL "not a directory\n")
  fail("--out naming a file changed the file")
endif()

# One output file cannot be written (a directory stands in its way): status 3, and the files
# of --out are as they were (none replaced before the failure was found).
set(blocked "${WORK_DIR}/blocked")
make_previous("${blocked}")
file(MAKE_DIRECTORY "${blocked}/trace_smooth.csv")
run_program("${P}" 3 "trace_smooth.csv': Is a directory" OFF "${blocked}" --scenario smooth
  --tf 0.05)
file(REMOVE_RECURSE "${blocked}/trace_smooth.csv")
expect_previous("${blocked}" "paper_figures with a directory in the way" OFF)

# A run killed half-way (execute_process's TIMEOUT kills it) leaves --out as it was: no
# truncated metrics.csv, only the hidden staging directory.
set(killed "${WORK_DIR}/killed")
make_previous("${killed}")
execute_process(COMMAND "${P}" --out "${killed}" --tf 199.983 --substeps 200
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 2)
if(rc EQUAL 0)
  fail("paper_figures --tf 199.983 --substeps 200 finished within 2 s; the kill test needs a longer run")
endif()
expect_previous("${killed}" "paper_figures killed after 2 s" ON)

# A prime-length u̇ window costs no more than a smooth one: tf = 199.983 s (a window of
# 99991 samples, prime) now finishes like any other 200 s run; its spectrum took ~2 minutes
# before. One sub-step per sample keeps the simulation short (the window is the same), so
# what is left is the measures' cost. The 1.2x bound itself is checked without timing in
# test_chattering.cpp; measured run times are in the README.
set(prime "${WORK_DIR}/prime")
execute_process(COMMAND "${P}" --out "${prime}" --scenario super_twisting --tf 199.983
  --substeps 1
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT EXISTS "${prime}/metrics.csv")
  fail("paper_figures --tf 199.983 exited with '${rc}' (${err})")
endif()
file(GLOB leftovers "${prime}/.partial-*")
if(leftovers)
  fail("a successful run left its staging directory: ${leftovers}")
endif()

# A successful run replaces the previous files it writes and keeps the others.
set(replaced "${WORK_DIR}/replaced")
make_previous("${replaced}")
execute_process(COMMAND "${P}" --out "${replaced}" --scenario smooth --tf 0.1
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 60)
file(READ "${replaced}/metrics.csv" text)
file(READ "${replaced}/law_comparison.csv" other)
if(NOT rc EQUAL 0 OR NOT text MATCHES "^scenario,T," OR NOT other MATCHES "^previous")
  fail("a good run into a full --out: status '${rc}', metrics.csv '${text}', other '${other}'")
endif()

# Long arguments are truncated in the message.
string(REPEAT "9" 300 long)
bad("${P}" "got '9999999999999999999999999999999999999999...'" --tf "${long}x")
bad("${P}" "unknown scenario '" --scenario "${long}")

# --- more bad command lines ---------------------------------------------------------------
bad("${P}" "--tf must be a finite decimal number, got ''" --tf=)
bad("${P}" "--tf must be a finite decimal number" --tf .)
bad("${P}" "--tf must be a finite decimal number" --tf -)
bad("${P}" "--tf must be a finite decimal number" --tf e5)
bad("${P}" "--tf must be a finite decimal number" --tf 1e)
bad("${P}" "--tf must be a finite decimal number" --tf 1e+)
bad("${P}" "--tf must be a finite decimal number" --tf 1.5.2)
bad("${P}" "--tf must be a finite decimal number" --tf 1,5)
bad("${P}" "--tf must be a finite decimal number" --tf infinity)
bad("${P}" "--tf must be a finite decimal number" --tf NaN)
bad("${P}" "--tf must be a finite decimal number" --tf 1e999)
bad("${P}" "--tf must be a finite decimal number" --tf=--5)
bad("${P}" "--tf must be > 0" --tf -0)
bad("${P}" "--T must be below 0.01" --T 0.01)
bad("${P}" "--T must be > 0" --T 0.0e5)
bad("${P}" "--sigma0 must be a finite decimal number" --sigma0 1e400)
bad("${P}" "--sigma0 must be a finite decimal number" --sigma0 --tf)
bad("${P}" "--substeps must be an integer" --substeps +5)
bad("${P}" "--substeps must be an integer" --substeps 05x)
bad("${P}" "--substeps must be an integer" --substeps 99999999999)
bad("${P}" "--substeps must be an integer" --substeps 1e3)
bad("${P}" "--substeps must be an integer" --substeps -3)
bad("${P}" "--substeps must be an integer" --substeps " 5")
bad("${P}" "--substeps must be an integer" --substeps 0x10)
bad("${P}" "option '--help' takes no value" --help=yes)
bad("${P}" "unexpected argument '--'" --)
bad("${P}" "unexpected argument '-T'" -T 1)
bad("${P}" "--out must not be empty" --out=)
bad("${P}" "unknown scenario ''" --scenario=)
bad("${P}" "--integrator must be euler or rk4, got 'EULER'" --integrator EULER)
string(ASCII 1 control)
bad("${P}" "unknown option '--tf\\x01'" "--tf${control}=1")
bad("${A}" "--tf must be at most 1000" --tf 1001)
bad("${A}" "--tf must be at least" --tf 0.015)
bad("${A}" "--substeps must be an integer" --substeps 0x10)
bad("${A}" "--tf must be a finite decimal number" --tf " 1")
bad("${L}" "--T must be > 0" --T 0)
bad("${L}" "--tf must cover at least 20 samples" --tf 0.01)
bad("${L}" "unknown option '--bogus'" --bogus)
bad("${L}" "--tf must be a finite decimal number" --tf "1 ")
bad("${L}" "option '--T' needs a value" --T)

# --- --help documents the statuses ----------------------------------------------------------
foreach(program IN ITEMS P A L)
  execute_process(COMMAND "${${program}}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE help
    TIMEOUT 30)
  foreach(word IN ITEMS "3 I/O error" "4 a" "diverged" ".partial-")
    string(FIND "${help}" "${word}" at)
    if(at EQUAL -1 OR NOT rc EQUAL 0)
      fail("${${program}} --help does not mention '${word}'")
    endif()
  endforeach()
endforeach()

message(STATUS "run_cli_contract_test.cmake: ${checked} failing command lines checked")
