# ctest examples_law_comparison_double_integrator: part 2 of law_comparison (issue 17 item 8).
#   cmake -DLAW_COMPARISON=<exe> -DWORK_DIR=<dir> -P run_law_comparison_test.cmake
# Runs `law_comparison --plant double_integrator --tf 10 --timing-updates 2000` (the ns/update
# timing at its default 200 000 updates takes 27 s of a -O0 build) (ÿ = u + 0.5·sin 2t from y = 1,
# T = 1 ms) and checks law_comparison_double_integrator.csv: the header, one row per law, every
# number finite (settling_time may be nan only for PID and LQR, whose sinusoidal steady error
# never enters the 2 % band), every law reached its band, and max|y| over [tf/2, tf] below
# the bound of each law. The bounds are the values measured at --tf 10 (x86-64 g++ 12) times
# a margin of about 10 for the sliding laws (their accuracy depends on the chattering's
# phase); for PID and LQR the steady error is the linear loop's response to d, predicted
# 0.044 (PID, poles (s + 2)³) and 0.062 (LQR, continuous K = (3.16, 4.04)), measured 0.042
# and 0.063, bound 1.3 × that.
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS LAW_COMPARISON WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_law_comparison_test.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake")  # fail()

execute_process(
  COMMAND "${LAW_COMPARISON}" --out "${WORK_DIR}" --plant double_integrator --tf 10
          --timing-updates 2000
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "law_comparison --plant double_integrator failed (${rc}):\n${out}\n${err}")
endif()
if(EXISTS "${WORK_DIR}/law_comparison.csv")
  fail("--plant double_integrator wrote part 1's law_comparison.csv")
endif()

# law name -> bound on max|y| over [5, 10] s (measured value in the comment)
set(laws
  "twisting=5e-4"                                   # 6.6e-5
  "continuous twisting=4e-3"                        # 4.4e-4
  "nested HOSM r = 2 (full state)=5e-5"             # 5.0e-6
  "quasi-continuous HOSM r = 2 (full state)=3e-5"   # 3.2e-6
  "super-twisting on terminal surface=5e-6"         # 4.5e-7
  "super-twisting on nonsingular TSM=2e-5"          # 1.7e-6
  "super-twisting on fast TSM=1e-6"                 # 1.0e-7
  "PID on y=0.055"                                  # 0.042
  "LQR on (y, ẏ)=0.082")                            # 0.063

file(STRINGS "${WORK_DIR}/law_comparison_double_integrator.csv" lines ENCODING UTF-8)
list(POP_FRONT lines header)
set(expected_header "law,actuator,accuracy,hf_fraction,mean_abs_dudot_change,reaching_time,ns_per_update,ise,iae,itae,rmse,settling_time,overshoot,control_effort,total_variation,gains,source")
if(NOT header STREQUAL expected_header)
  fail("header is '${header}'")
endif()
# (the source column has ';', so lines is no clean CMake list: count the rows in the text)
file(READ "${WORK_DIR}/law_comparison_double_integrator.csv" text)
string(REGEX MATCHALL "\n\"[^\"\n]*\",ideal," rows "${text}")
list(LENGTH rows n)
list(LENGTH laws n_laws)
if(NOT n EQUAL n_laws)
  fail("${n} rows, expected ${n_laws}")
endif()
set(columns accuracy hf_fraction mean_abs_dudot_change reaching_time ns_per_update ise iae itae
    rmse settling_time overshoot control_effort total_variation)
set(number "^[0-9]+(\\.[0-9]+)?(e[-+][0-9]+)?$")
foreach(entry IN LISTS laws)
  string(REGEX MATCH "^(.*)=([^=]*)$" _ "${entry}")
  set(law "${CMAKE_MATCH_1}")
  set(bound "${CMAKE_MATCH_2}")
  set(row "")
  foreach(line IN LISTS lines)
    string(FIND "${line}" "\"${law}\",ideal," at)
    if(at EQUAL 0)
      set(row "${line}")
    endif()
  endforeach()
  if(row STREQUAL "")
    fail("no row for '${law}'")
    continue()
  endif()
  string(LENGTH "\"${law}\",ideal," skip)
  string(SUBSTRING "${row}" ${skip} -1 rest)
  string(REPLACE "," ";" fields "${rest}")
  list(SUBLIST fields 0 13 values)
  foreach(column value IN ZIP_LISTS columns values)
    if(column STREQUAL "settling_time" AND value STREQUAL "nan" AND law MATCHES "^(PID|LQR)")
      continue()
    endif()
    if(NOT value MATCHES "${number}")
      fail("${law}: ${column} = '${value}' is not a finite non-negative number")
    endif()
  endforeach()
  list(GET values 0 accuracy)
  if(NOT accuracy LESS bound)
    fail("${law}: max|y| over [tf/2, tf] = ${accuracy}, bound ${bound}")
  endif()
  if(NOT accuracy GREATER 0)
    fail("${law}: max|y| over [tf/2, tf] = ${accuracy} (exactly 0?)")
  endif()
  message(STATUS "${law}: max|y| = ${accuracy} < ${bound}")
endforeach()
