# The checks every example's failing command line must pass, shared by the
# run_*_test.cmake scripts of this directory (include() it with its full path:
# include("${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake")).
#
# fail(<what>): reports a failed check; the script goes on and fails at its end.
function(fail what)
  message(SEND_ERROR "FAIL: ${what}")
endfunction()

# check_one_line_error(<program name> <shown command> <rc> <expected status> <stderr>
#                      <stdout> <needle> <stdout must be empty: ON/OFF>)
# The program exited with the expected status and printed exactly one stderr line
# "<name>: error: ...<needle>..."; with ON, nothing on stdout (it failed before computing).
function(check_one_line_error name cmd rc status err out needle quiet)
  if(NOT rc EQUAL status)
    fail("'${cmd}' exited with '${rc}', expected ${status} (stderr: ${err})")
  endif()
  if(err MATCHES "\n")
    fail("'${cmd}' printed more than one line on stderr: ${err}")
  endif()
  string(FIND "${err}" "${needle}" at)
  if(at EQUAL -1 OR NOT err MATCHES "^${name}: error: ")
    fail("'${cmd}': stderr '${err}' does not read '${name}: error: ...${needle}...'")
  endif()
  if(quiet AND NOT out STREQUAL "")
    fail("'${cmd}' printed on stdout (it computed before failing): ${out}")
  endif()
endfunction()
