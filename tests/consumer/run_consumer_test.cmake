# Builds and runs tests/consumer against hosm, as a ctest:
#
#   cmake -DMODE=<find_package|add_subdirectory> -DWORK_DIR=<scratch dir>
#         -DHOSM_SOURCE_DIR=<hosm source> -DHOSM_BUILD_DIR=<hosm build tree>
#         -DCONSUMER_SOURCE_DIR=<tests/consumer> -DCONSUMER_GENERATOR=<generator>
#         -DCONSUMER_CXX_COMPILER=<compiler> -DCTEST_COMMAND=<ctest>
#         [-DCONSUMER_GENERATOR_PLATFORM=..] [-DCONSUMER_GENERATOR_TOOLSET=..]
#         [-DCONSUMER_MAKE_PROGRAM=..] [-DCONSUMER_CXX_FLAGS=..]
#         [-DCONSUMER_TOOLCHAIN_FILE=..] [-DCONSUMER_CONFIG=<build type>]
#         -P run_consumer_test.cmake
#
# find_package:     cmake --install <hosm build> --prefix <WORK_DIR>/prefix, then
#                   configure the consumer with -DCMAKE_PREFIX_PATH=<that prefix>.
# add_subdirectory: configure the consumer with -DHOSM_SOURCE_DIR=<hosm source>.
# Then build the consumer and run its executable (through its own ctest).
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS MODE WORK_DIR HOSM_SOURCE_DIR HOSM_BUILD_DIR CONSUMER_SOURCE_DIR
                     CONSUMER_GENERATOR CONSUMER_CXX_COMPILER CTEST_COMMAND)
  if("${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT MODE MATCHES "^(find_package|add_subdirectory)$")
  message(FATAL_ERROR "run_consumer_test.cmake: MODE must be find_package or add_subdirectory, not '${MODE}'")
endif()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs a command, echoing it; any failure fails the test.
function(run_step)
  execute_process(COMMAND ${ARGN}
    COMMAND_ECHO STDOUT
    COMMAND_ERROR_IS_FATAL ANY)
endfunction()

set(config_args)       # cmake --install / --build
set(ctest_config_args) # ctest
if(NOT "${CONSUMER_CONFIG}" STREQUAL "")
  set(config_args --config "${CONSUMER_CONFIG}")
  set(ctest_config_args -C "${CONSUMER_CONFIG}")
endif()

set(configure_args
  -S "${CONSUMER_SOURCE_DIR}"
  -B "${build}"
  -G "${CONSUMER_GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}"
  "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
  # Only the prefix we pass may satisfy find_package(hosm).
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(NOT "${CONSUMER_GENERATOR_PLATFORM}" STREQUAL "")
  list(APPEND configure_args -A "${CONSUMER_GENERATOR_PLATFORM}")
endif()
if(NOT "${CONSUMER_GENERATOR_TOOLSET}" STREQUAL "")
  list(APPEND configure_args -T "${CONSUMER_GENERATOR_TOOLSET}")
endif()
if(NOT "${CONSUMER_MAKE_PROGRAM}" STREQUAL "")
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${CONSUMER_MAKE_PROGRAM}")
endif()
if(NOT "${CONSUMER_TOOLCHAIN_FILE}" STREQUAL "")
  list(APPEND configure_args "-DCMAKE_TOOLCHAIN_FILE=${CONSUMER_TOOLCHAIN_FILE}")
endif()
if(NOT "${CONSUMER_CONFIG}" STREQUAL "")
  # Used by single-config generators, ignored by multi-config ones.
  list(APPEND configure_args "-DCMAKE_BUILD_TYPE=${CONSUMER_CONFIG}")
endif()

if(MODE STREQUAL "find_package")
  run_step("${CMAKE_COMMAND}" --install "${HOSM_BUILD_DIR}" --prefix "${prefix}" ${config_args})
  # The library is installed; the paper's experiments (experiments/include) are not.
  if(NOT EXISTS "${prefix}/include/hosm/paper/laws.hpp")
    message(FATAL_ERROR "the install lacks hosm/paper/laws.hpp (the paper's laws are library)")
  endif()
  foreach(h IN ITEMS paper/scenarios.hpp paper/batch.hpp paper/accuracy_chain.hpp design/family_batch.hpp)
    if(EXISTS "${prefix}/include/hosm/${h}")
      message(FATAL_ERROR "the install has hosm/${h}: the paper's experiments must not be installed")
    endif()
  endforeach()
  list(APPEND configure_args
    "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DHOSM_EXPECTED_PREFIX=${prefix}")
else()
  list(APPEND configure_args "-DHOSM_SOURCE_DIR=${HOSM_SOURCE_DIR}")
endif()

run_step("${CMAKE_COMMAND}" ${configure_args})
run_step("${CMAKE_COMMAND}" --build "${build}" ${config_args})
run_step("${CTEST_COMMAND}" --test-dir "${build}" ${ctest_config_args} --output-on-failure --no-tests=error)

message(STATUS "consumer_${MODE}: OK")
