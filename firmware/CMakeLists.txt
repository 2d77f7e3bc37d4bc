# hosm firmware for a Cortex-M4F (QEMU's mps2-an386), built by the `embedded` preset
# (cmake/toolchain-arm-none-eabi-cortex-m4f.cmake; HOSM_BUILD_FIRMWARE=ON).
#
#   eq14_firmware           the eq. 14 controller in float over the recorded σ of the paper's
#                           smooth scenario, compared with the host's float u (eq14_firmware.cpp)
#   baseline_firmware       the same program without the controller (flash/RAM by difference)
#   value_of_error_firmware calls value() on an error Result: must stop through abort()
#
# ctests (run in qemu-system-arm through CMAKE_CROSSCOMPILING_EMULATOR, semihosting output):
#   firmware_eq14, firmware_baseline, firmware_value_of_error,
#   firmware_no_heap_no_stdio  (nm: no operator new, malloc, std::string, printf family, fputs)
#   firmware_sizes             (arm-none-eabi-size: the README's table)
if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "arm" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "hosm: firmware/ needs the arm-none-eabi toolchain "
    "(cmake --preset embedded)")
endif()

# The largest difference, in ulps, allowed between the firmware's u_k and the host's: not 0,
# because newlib's cbrtf (sig(σ)^⅓, the integrand of eq. 14, and the filter's manifold)
# differs from glibc's in the last bit on 925 of the 2000 recorded σ_k, and the integrators
# carry those differences on. Measured with this preset (GCC's default -ffp-contract=fast,
# so VFMA.F32 where it fits): 14 ulp, 858 of 2000 u_k bit-identical; with -ffp-contract=off:
# 13 ulp, 1088 bit-identical (README, "ARM targets").
set(HOSM_FIRMWARE_MAX_ULPS 14 CACHE STRING
  "Largest allowed difference (ulps) between the firmware's u and the host's float u")

enable_language(C) # startup.c: C++ may not call main

set(hosm_firmware_linker_script "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld")

# hosm_add_firmware(<name> [definitions...])
function(hosm_add_firmware name)
  add_executable(${name} eq14_firmware.cpp startup.c)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE hosm::hosm)
  # sqrt as the one VSQRT.F32 instruction, without newlib's errno wrapper (which would put
  # newlib's 96-byte reentrancy structure into RAM); the results are the same.
  target_compile_options(${name} PRIVATE -fno-math-errno)
  target_compile_definitions(${name} PRIVATE
    HOSM_FIRMWARE_MAX_ULPS=${HOSM_FIRMWARE_MAX_ULPS} ${ARGN})
  target_link_options(${name} PRIVATE
    "-T${hosm_firmware_linker_script}" "-Wl,-Map=$<TARGET_FILE:${name}>.map")
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS "${hosm_firmware_linker_script}")
  hosm_target_warnings(${name})
endfunction()

hosm_add_firmware(eq14_firmware)
hosm_add_firmware(baseline_firmware HOSM_FIRMWARE_CONTROLLER=0)
hosm_add_firmware(value_of_error_firmware HOSM_FIRMWARE_VALUE_OF_ERROR=1)

add_test(NAME firmware_eq14 COMMAND eq14_firmware)
set_tests_properties(firmware_eq14 PROPERTIES LABELS firmware TIMEOUT 300
  PASS_REGULAR_EXPRESSION "firmware: all checks passed\nfirmware: _exit\\(0\\)")

add_test(NAME firmware_baseline COMMAND baseline_firmware)
set_tests_properties(firmware_baseline PROPERTIES LABELS firmware TIMEOUT 300
  PASS_REGULAR_EXPRESSION "firmware: all checks passed")

# value() of an error Result: the failure handler names the parameter, then abort() ends
# the program (the firmware's abort(), startup.c: semihosting exit with failure).
add_test(NAME firmware_value_of_error COMMAND value_of_error_firmware)
set_tests_properties(firmware_value_of_error PROPERTIES LABELS firmware TIMEOUT 300
  PASS_REGULAR_EXPRESSION "calling value\\(\\) on the error Result\nfirmware: configuration failure: [A-Za-z:]+ parameter sample_period\nfirmware: abort\\(\\)"
  FAIL_REGULAR_EXPRESSION "value\\(\\) of an error Result returned")

add_test(NAME firmware_no_heap_no_stdio
  COMMAND "${CMAKE_COMMAND}"
    "-DNM=${HOSM_ARM_NM}"
    "-DFIRMWARE=$<TARGET_FILE:eq14_firmware>;$<TARGET_FILE:value_of_error_firmware>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake")
set_tests_properties(firmware_no_heap_no_stdio PROPERTIES LABELS firmware)

add_test(NAME firmware_sizes
  COMMAND "${CMAKE_COMMAND}"
    "-DSIZE=${HOSM_ARM_SIZE}"
    "-DWITH=$<TARGET_FILE:eq14_firmware>"
    "-DWITHOUT=$<TARGET_FILE:baseline_firmware>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/report_sizes.cmake")
set_tests_properties(firmware_sizes PROPERTIES LABELS firmware
  PASS_REGULAR_EXPRESSION "controller alone")
