/* Output and exit of the hosm firmware through ARM semihosting (QEMU: -semihosting-config
   enable=on,target=native): a `bkpt 0xAB` with the operation in r0 and its argument in r1.
   Two operations, no C library stdio: SYS_WRITE0 (a NUL-terminated string to the host's
   stdout) and SYS_EXIT (QEMU exits with status 0 for ADP_Stopped_ApplicationExit, 1 for any
   other reason). C and C++ (startup.c and eq14_firmware.cpp both use it). */
#ifndef HOSM_FIRMWARE_SEMIHOSTING_H
#define HOSM_FIRMWARE_SEMIHOSTING_H

#include <stdint.h>

static inline uint32_t semihost(uint32_t operation, const void* argument) {
  uint32_t result;
  __asm__ volatile(
      "mov r0, %1\n\t"
      "mov r1, %2\n\t"
      "bkpt 0xAB\n\t"
      "mov %0, r0"
      : "=r"(result)
      : "r"(operation), "r"(argument)
      : "r0", "r1", "memory");
  return result;
}

/* SYS_WRITE0 */
static inline void semihost_write(const char* text) { semihost(0x04U, text); }

/* SYS_EXIT; on 32-bit ARM it takes the reason itself in r1. */
__attribute__((noreturn)) static inline void semihost_exit(int success) {
  const uint32_t application_exit = 0x20026U; /* ADP_Stopped_ApplicationExit */
  const uint32_t runtime_error = 0x20023U;    /* ADP_Stopped_RunTimeErrorUnknown */
  semihost(0x18U, (const void*)(uintptr_t)(success ? application_exit : runtime_error));
  for (;;) {
  }
}

/* An unsigned number in decimal. */
static inline void semihost_write_unsigned(uint32_t value) {
  char text[11];
  char* p = text + sizeof text;
  *--p = '\0';
  do {
    *--p = (char)('0' + value % 10U);
    value /= 10U;
  } while (value != 0U);
  semihost_write(p);
}

/* A 32-bit word as 0x + 8 hexadecimal digits (e.g. the bits of a float). */
static inline void semihost_write_hex(uint32_t value) {
  char text[11];
  int i;
  text[0] = '0';
  text[1] = 'x';
  for (i = 0; i < 8; ++i) {
    const unsigned nibble = (unsigned)((value >> (28 - 4 * i)) & 0xFU);
    text[2 + i] = (char)(nibble < 10U ? '0' + nibble : 'a' + (nibble - 10U));
  }
  text[10] = '\0';
  semihost_write(text);
}

#endif
