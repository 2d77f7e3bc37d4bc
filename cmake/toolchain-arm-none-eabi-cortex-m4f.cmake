# Bare-metal Cortex-M4F (ARMv7E-M, single-precision FPU fpv4-sp-d16, hard-float ABI) with
# Debian's gcc-arm-none-eabi and newlib-nano, no exceptions, no RTTI.
#
#   cmake --workflow --preset embedded
#
# Builds firmware/ (the eq. 14 controller in float on the mps2-an386 board, see
# firmware/CMakeLists.txt), which runs under qemu-system-arm through CMAKE_CROSSCOMPILING_EMULATOR
# with semihosting for its output and exit status. Eigen is header-only and architecture
# independent: the host's libeigen3-dev is used (hosm::hosm links Eigen3::Eigen).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No OS to link a test program against during compiler checks.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(HOSM_CORTEX_M4F_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${HOSM_CORTEX_M4F_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
  "${HOSM_CORTEX_M4F_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
# newlib-nano; startup code, _exit and abort are the firmware's own (semihosting). No
# nosys.specs: a program that needs another system call (or _sbrk, the heap) does not link.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs -Wl,--gc-sections")

find_program(HOSM_ARM_SIZE arm-none-eabi-size)
find_program(HOSM_ARM_NM arm-none-eabi-nm)

# The firmware runs on QEMU's MPS2 AN386 board (Cortex-M4 with FPU), semihosting for output
# and the exit status.
find_program(HOSM_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR
  "${HOSM_QEMU_SYSTEM_ARM};-M;mps2-an386;-nographic;-monitor;none;-serial;none;-semihosting-config;enable=on,target=native;-kernel")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3's package directory (host, arch-independent)")
endif()
