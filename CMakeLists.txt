cmake_minimum_required(VERSION 3.25)

project(hosm
  VERSION 0.1.0
  DESCRIPTION "Header-only C++20 library for higher-order sliding-mode control"
  LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------
# Options. Tests, examples and benchmarks are built only when hosm is the
# top-level project, so that add_subdirectory()/FetchContent consumers get the
# library target and nothing else.
# ---------------------------------------------------------------------------
option(HOSM_BUILD_TESTS        "Build the hosm unit tests"                        ${PROJECT_IS_TOP_LEVEL})
option(HOSM_BUILD_EXAMPLES     "Build the hosm examples"                          ${PROJECT_IS_TOP_LEVEL})
option(HOSM_BUILD_BENCH        "Build the hosm benchmarks (needs google-benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(HOSM_WARNINGS_AS_ERRORS "Treat warnings in hosm's own targets as errors"   ${PROJECT_IS_TOP_LEVEL})
option(HOSM_BENCH_NATIVE       "Compile the benchmarks with -march=native"        OFF)
option(HOSM_INSTALL            "Generate hosm's install and package-config rules" ON)
option(HOSM_BUILD_DOCS         "Build the API reference with Doxygen (target docs)" OFF)
option(HOSM_BUILD_FIRMWARE     "Build the Cortex-M4F firmware (firmware/; the embedded preset)" OFF)

include("${PROJECT_SOURCE_DIR}/cmake/hosmWarnings.cmake")
include("${PROJECT_SOURCE_DIR}/cmake/hosmDependencies.cmake")

# ---------------------------------------------------------------------------
# The library: header-only, so an INTERFACE target. Usage requirements are
# only what a consumer genuinely needs (C++20, the include path, Eigen); the
# warning flags live on hosm's own tests/examples/benchmarks, never here.
# ---------------------------------------------------------------------------
add_library(hosm INTERFACE)
add_library(hosm::hosm ALIAS hosm)

target_compile_features(hosm INTERFACE cxx_std_20)
target_include_directories(hosm INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hosm INTERFACE Eigen3::Eigen)

# The paper's numerical experiments: its scenarios, runs and claim bounds, the batch runners
# behind the Python sweeps (experiments/include/hosm/{paper,design}/). hosm's examples, tests,
# benchmarks and Python package use them; they are not part of the library, so they are
# neither installed nor exported (tests/consumer checks that an install leaves them out).
add_library(hosm_experiments INTERFACE)
target_include_directories(hosm_experiments INTERFACE "${PROJECT_SOURCE_DIR}/experiments/include")
target_link_libraries(hosm_experiments INTERFACE hosm::hosm)

# ---------------------------------------------------------------------------
# Install + package config, so that `find_package(hosm CONFIG)` works.
# Header-only and architecture independent, hence DATADIR (share/) rather
# than LIBDIR for the CMake package files.
# ---------------------------------------------------------------------------
if(HOSM_INSTALL)
  set(HOSM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/hosm"
    CACHE STRING "Where to install hosm's CMake package files (relative to the prefix)")
  mark_as_advanced(HOSM_INSTALL_CMAKEDIR)

  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/hosm"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

  install(TARGETS hosm EXPORT hosmTargets)
  install(EXPORT hosmTargets
    NAMESPACE hosm::
    DESTINATION "${HOSM_INSTALL_CMAKEDIR}")

  configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/hosmConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/hosmConfig.cmake"
    INSTALL_DESTINATION "${HOSM_INSTALL_CMAKEDIR}")
  write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/hosmConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES
    "${PROJECT_BINARY_DIR}/hosmConfig.cmake"
    "${PROJECT_BINARY_DIR}/hosmConfigVersion.cmake"
    DESTINATION "${HOSM_INSTALL_CMAKEDIR}")
endif()

# ---------------------------------------------------------------------------
# Tests, examples, benchmarks.
# ---------------------------------------------------------------------------
if(HOSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HOSM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(HOSM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HOSM_BUILD_DOCS)
  add_subdirectory(docs)
endif()

# Bare-metal Cortex-M4F firmware, run under qemu-system-arm (cmake --workflow --preset embedded).
if(HOSM_BUILD_FIRMWARE)
  enable_testing()
  add_subdirectory(firmware)
endif()
