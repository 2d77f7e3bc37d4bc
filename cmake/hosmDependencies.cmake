# Third-party dependencies of hosm, taken from the system (find_package in CONFIG mode).
#
# They are Debian/Ubuntu packages, installed by cmake/install-dependencies.sh (the README's
# two commands run it first). A missing one stops configuration with a message that names
# the package and the script; nothing is downloaded at configure time.
# Included from the top-level CMakeLists.txt at directory scope, so the imported targets and
# CMAKE_MODULE_PATH changes are visible to tests/, examples/ and bench/.

function(hosm_missing_dependency what package)
  message(FATAL_ERROR
    "hosm: ${what} not found. Install it with cmake/install-dependencies.sh "
    "(Debian/Ubuntu package '${package}'), or point CMAKE_PREFIX_PATH at an installation.")
endfunction()

# Eigen (required: public dependency of hosm::hosm)
find_package(Eigen3 3.3 CONFIG QUIET)
if(Eigen3_FOUND)
  message(STATUS "hosm: using Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
else()
  hosm_missing_dependency("Eigen3 >= 3.3" libeigen3-dev)
endif()

# Catch2 v3 (tests only). Catch2Config.cmake appends its own directory (which holds
# Catch.cmake) to CMAKE_MODULE_PATH, so include(Catch) works in tests/.
if(HOSM_BUILD_TESTS)
  find_package(Catch2 3 CONFIG QUIET)
  if(Catch2_FOUND)
    message(STATUS "hosm: using Catch2 ${Catch2_VERSION} from ${Catch2_DIR}")
  else()
    hosm_missing_dependency("Catch2 3" "catch2 (Debian 12: from bookworm-backports)")
  endif()
endif()

# Google Benchmark (benchmarks only)
if(HOSM_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  if(benchmark_FOUND)
    message(STATUS "hosm: using google-benchmark ${benchmark_VERSION} from ${benchmark_DIR}")
  else()
    hosm_missing_dependency("Google Benchmark" libbenchmark-dev)
  endif()
endif()
