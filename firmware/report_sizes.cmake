# The flash and RAM of the eq. 14 controller alone: arm-none-eabi-size of the firmware with
# the controller and of the same program without it, and their difference.
#   cmake -DSIZE=<arm-none-eabi-size> -DWITH=<elf> -DWITHOUT=<elf> -P report_sizes.cmake
# flash = text + data (code, constants, initial values), RAM = data + bss (the stack, at the
# top of RAM, is not included).
function(berkeley_size elf out_flash out_ram)
  execute_process(COMMAND "${SIZE}" -B "${elf}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SIZE} ${elf} failed")
  endif()
  string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" m "${out}")
  if(NOT m)
    message(FATAL_ERROR "cannot read the size of ${elf}:\n${out}")
  endif()
  math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
  math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
  message("${out}")
  set(${out_flash} ${flash} PARENT_SCOPE)
  set(${out_ram} ${ram} PARENT_SCOPE)
endfunction()

berkeley_size("${WITH}" flash_with ram_with)
berkeley_size("${WITHOUT}" flash_without ram_without)
math(EXPR flash_controller "${flash_with} - ${flash_without}")
math(EXPR ram_controller "${ram_with} - ${ram_without}")
message("| program | flash [bytes] | RAM [bytes] |")
message("|---|---:|---:|")
message("| with the eq. 14 controller | ${flash_with} | ${ram_with} |")
message("| without it | ${flash_without} | ${ram_without} |")
message("| controller alone | ${flash_controller} | ${ram_controller} |")
if(flash_controller LESS_EQUAL 0)
  message(FATAL_ERROR "the controller adds no flash: the baseline is not the program without it")
endif()
