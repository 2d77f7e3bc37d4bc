# ctest docs_equation_refs_broken_anchor: shows that check_equation_refs.py catches a broken
# anchor. Copies docs/equations.md without its eq-14 anchor into WORK_DIR, runs the checker on
# the real tree against that copy, and passes only if the checker fails naming eq-14.
#
#   cmake -DPYTHON=... -DSCRIPT=.../check_equation_refs.py -DSOURCE_DIR=... -DWORK_DIR=...
#         -P run_broken_anchor_test.cmake
foreach(var PYTHON SCRIPT SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_broken_anchor_test.cmake: ${var} not set")
  endif()
endforeach()

file(READ "${SOURCE_DIR}/docs/equations.md" text)
string(FIND "${text}" "<a id=\"eq-14\"></a>" at)
if(at EQUAL -1)
  message(FATAL_ERROR "docs/equations.md has no <a id=\"eq-14\"></a> to remove")
endif()
string(REPLACE "<a id=\"eq-14\"></a>" "" broken "${text}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(broken_file "${WORK_DIR}/equations_without_eq14.md")
file(WRITE "${broken_file}" "${broken}")

execute_process(
  COMMAND "${PYTHON}" "${SCRIPT}" --root "${SOURCE_DIR}" --equations "${broken_file}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message(STATUS "checker on the broken copy (exit ${rc}):\n${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "check_equation_refs.py passed although the eq-14 anchor was removed")
endif()
if(NOT out MATCHES "cites docs/equations\\.md#eq-14, which docs/equations\\.md does not define")
  message(FATAL_ERROR "check_equation_refs.py failed, but not by naming the missing eq-14 anchor")
endif()
