/* Startup code of the hosm firmware for QEMU's mps2-an386 (Cortex-M4F), with
   firmware/mps2_an386.ld: the vector table (initial stack pointer, reset and fault handlers),
   the reset handler (enable the FPU, copy .data, zero .bss, run the static constructors, call
   main, exit through semihosting), _exit, and abort. No heap: there is no _sbrk, so a program
   that pulls in malloc does not link. C, because C++ may not call main.

   abort() is the firmware's own, as usual on bare metal: newlib's raises SIGABRT, and its
   signal table is allocated with malloc on first use, which would put the heap into every
   program that can abort (hosm's non-throwing failure path ends in std::abort()). */
#include "semihosting.h"

#include <stdint.h>
#include <string.h>

extern uint32_t _stack_top;
extern uint32_t _data_load;
extern uint32_t _data_start;
extern uint32_t _data_end;
extern uint32_t _bss_start;
extern uint32_t _bss_end;
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
__attribute__((noreturn)) void Reset_Handler(void);
__attribute__((noreturn)) void Fault_Handler(void);
__attribute__((noreturn)) void _exit(int status);
__attribute__((noreturn)) void abort(void);

void _exit(int status) {
  semihost_write("firmware: _exit(");
  semihost_write_unsigned((uint32_t)status);
  semihost_write(")\n");
  semihost_exit(status == 0);
}

void abort(void) {
  semihost_write("firmware: abort()\n");
  semihost_exit(0);
}

typedef void (*Handler)(void);

/* Cortex-M vector table: initial SP, then reset, NMI, HardFault, MemManage, BusFault,
   UsageFault (the rest are unused by this firmware). */
struct VectorTable {
  void* initial_stack_pointer;
  Handler handlers[6];
};
__attribute__((section(".vectors"), used)) const struct VectorTable vector_table = {
    &_stack_top,
    {Reset_Handler, Fault_Handler, Fault_Handler, Fault_Handler, Fault_Handler, Fault_Handler}};

void Fault_Handler(void) {
  semihost_write("firmware: fault\n");
  semihost_exit(0);
}

void Reset_Handler(void) {
  /* CPACR: full access to CP10 and CP11 (the FPU), before any float instruction. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88U;
  *cpacr |= 0xFU << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");

  memcpy(&_data_start, &_data_load, (size_t)((char*)&_data_end - (char*)&_data_start));
  memset(&_bss_start, 0, (size_t)((char*)&_bss_end - (char*)&_bss_start));

  for (void (**f)(void) = __preinit_array_start; f != __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f != __init_array_end; ++f) (*f)();

  _exit(main());
}
