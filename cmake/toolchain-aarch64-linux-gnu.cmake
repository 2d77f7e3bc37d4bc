# Cross-compiles hosm for 64-bit ARM Linux (aarch64) with Debian's g++-aarch64-linux-gnu and
# runs the resulting programs (ctest, catch_discover_tests) under qemu-user.
#
#   cmake --workflow --preset cross-aarch64
#
# Dependencies for the target:
#   - the C/C++ runtime: /usr/aarch64-linux-gnu (from g++-aarch64-linux-gnu), also the
#     library root qemu-aarch64 is given with -L;
#   - Catch2 v3 for arm64: Debian's libcatch2-dev:arm64 conflicts with the amd64 one, so
#     cmake/install-dependencies.sh --all unpacks the arm64 package into HOSM_CROSS_PREFIX
#     (/opt/hosm-cross/aarch64) instead of installing it;
#   - Eigen: header-only and architecture independent, so the host's libeigen3-dev is used.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(HOSM_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${HOSM_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${HOSM_CROSS_TRIPLE}-g++)

set(HOSM_CROSS_SYSROOT /usr/${HOSM_CROSS_TRIPLE})
set(HOSM_CROSS_PREFIX /opt/hosm-cross/aarch64 CACHE PATH
  "Where cmake/install-dependencies.sh --all unpacked the arm64 Catch2 package")

# Programs built for the target run through qemu-user; -L gives it the target's dynamic
# loader and libraries.
find_program(HOSM_QEMU_AARCH64 qemu-aarch64 REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR "${HOSM_QEMU_AARCH64};-L;${HOSM_CROSS_SYSROOT}")

# Libraries and headers from the target's roots only; programs from the host. Packages from
# the target's roots first, then the given prefixes as they are (BOTH): a consumer's
# -DCMAKE_PREFIX_PATH=<an installed hosm> must be found as given (ctest consumer_find_package),
# and hosm and Eigen are architecture independent; Catch2 still comes from HOSM_CROSS_PREFIX,
# which is searched first.
set(CMAKE_FIND_ROOT_PATH "${HOSM_CROSS_PREFIX}" "${HOSM_CROSS_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# Eigen is the same for every architecture (Debian ships it as Arch: all).
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3's package directory (host, arch-independent)")
endif()
