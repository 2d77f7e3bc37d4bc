# The Python package hosm: its extension module hosm._core, built by scikit-build-core
# (`pip install ./python`) from the repository's headers (../include, and the paper's experiments
# in ../experiments/include) with nanobind.
cmake_minimum_required(VERSION 3.25)
project(hosm_python LANGUAGES CXX)

set(HOSM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." CACHE PATH "The hosm repository (its include/)")
if(NOT EXISTS "${HOSM_ROOT}/include/hosm/hosm.hpp")
  message(FATAL_ERROR "hosm python: ${HOSM_ROOT}/include/hosm/hosm.hpp not found; build from "
                      "the repository (pip install ./python) or set -DHOSM_ROOT=...")
endif()

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)  # Debian: libeigen3-dev (cmake/install-dependencies.sh)

# NOMINSIZE: nanobind compiles a module with -Os by default, which made simulate_batch 15-22 %
# slower than the same C++ loop in hosm_bench (-O3); with NOMINSIZE (the build type's -O3) the
# median overhead is -0.1 % / +1.6 % (bench/README.md, "Python batches and sweeps").
nanobind_add_module(_core NB_STATIC NOMINSIZE src/hosm_module.cpp)
target_compile_features(_core PRIVATE cxx_std_20)
target_include_directories(_core PRIVATE "${HOSM_ROOT}/include" "${HOSM_ROOT}/experiments/include")
target_link_libraries(_core PRIVATE Eigen3::Eigen)
# No floating-point flags of its own: the same compiler defaults as the C++ examples, so the
# same numbers (python/tests/test_paper.py compares with paper_figures).

install(TARGETS _core LIBRARY DESTINATION hosm)
