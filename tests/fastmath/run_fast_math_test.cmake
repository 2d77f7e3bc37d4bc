# ctest fast_math: what hosm promises under fast-math flags (README "Guarantees").
#   cmake -DCXX=<compiler> -DSOURCE=<fast_math_nan_policy.cpp> -DINCLUDES=<dir;dir>
#         -DWORK_DIR=<dir> -P run_fast_math_test.cmake
# -ffast-math, -ffinite-math-only and -Ofast: the build fails with hosm's #error naming the
# flag. -ffast-math -fno-finite-math-only: it builds, and the NaN policy holds at run time.
cmake_minimum_required(VERSION 3.25)
foreach(var IN ITEMS CXX SOURCE INCLUDES WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fast_math_test.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(include_flags)
foreach(dir IN LISTS INCLUDES)
  list(APPEND include_flags "-I${dir}")
endforeach()

foreach(flags IN ITEMS "-O2;-ffast-math" "-O2;-ffinite-math-only" "-Ofast")
  execute_process(
    COMMAND "${CXX}" -std=c++20 ${flags} ${include_flags} -c "${SOURCE}" -o "${WORK_DIR}/refused.o"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(rc EQUAL 0)
    message(SEND_ERROR "FAIL: '${flags}' compiled; hosm must refuse -ffinite-math-only")
  endif()
  string(FIND "${err}" "hosm: compiled with -ffinite-math-only" at)
  if(at EQUAL -1)
    message(SEND_ERROR "FAIL: '${flags}' failed without hosm's #error message: ${err}")
  endif()
  message(STATUS "fast_math: '${flags}' refused with hosm's #error")
endforeach()

set(exe "${WORK_DIR}/nan_policy")
execute_process(
  COMMAND "${CXX}" -std=c++20 -O2 -ffast-math -fno-finite-math-only ${include_flags}
    "${SOURCE}" -o "${exe}"
  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FAIL: -ffast-math -fno-finite-math-only did not compile: ${err}")
endif()
execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "FAIL: the NaN policy does not hold under -ffast-math -fno-finite-math-only: ${out}")
endif()
message(STATUS "fast_math: -ffast-math -fno-finite-math-only: ${out}")
