// Reset and exception entry for the Cortex-M4F and Cortex-M7 boards: the vector table,
// the C++ run-time set-up (FPU on, .data copied, .bss zeroed, static constructors, the stack
// painted so its high-water mark can be measured), then main(). main's result ends the
// emulation through semihosting.
#include <cstdint>

#include "turner/hal/cortex_m/semihosting.hpp"
#include "turner/hal/cortex_m/stack_watermark.hpp"

extern "C" {
extern std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern std::uint32_t __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int main();
[[noreturn]] void Reset_Handler();
void SysTick_Handler();
void PendSV_Handler();
void SVC_Handler();
void Default_Handler();
}

namespace {

using Handler = void (*)();

[[noreturn]] void fault() {
  constexpr char kMessage[] = "cortex-m: unexpected exception (hard fault or unhandled interrupt)\n";
  turner::hal::cortex_m::semihost_write({kMessage, sizeof(kMessage) - 1});
  turner::hal::cortex_m::semihost_exit(false);
}

}  // namespace

// Handlers an application may define; those it does not are faults.
extern "C" {
void Default_Handler() { fault(); }
__attribute__((weak, alias("Default_Handler"))) void SysTick_Handler();
__attribute__((weak, alias("Default_Handler"))) void PendSV_Handler();
__attribute__((weak, alias("Default_Handler"))) void SVC_Handler();
}

// The core's 16 system exceptions; the boards' external interrupts are not used.
struct VectorTable {
  const void* initial_stack;
  Handler handlers[15];
};

__attribute__((section(".vectors"), used)) const VectorTable kVectorTable = {
    __stack_top,
    {
        Reset_Handler,    // reset
        Default_Handler,  // NMI
        Default_Handler,  // hard fault
        Default_Handler,  // memory management
        Default_Handler,  // bus fault
        Default_Handler,  // usage fault
        nullptr,
        nullptr,
        nullptr,
        nullptr,
        SVC_Handler,
        Default_Handler,  // debug monitor
        nullptr,
        PendSV_Handler,
        SysTick_Handler,
    },
};

// No floating-point instruction may run before CPACR grants the FPU, so the first thing
// Reset_Handler does, in assembly where the compiler cannot place a VFP instruction first.
extern "C" [[noreturn]] void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n" ::
          : "r0", "r1", "memory");
  const std::uint32_t* from = __data_load;
  for (std::uint32_t* to = __data_start; to < __data_end;) *to++ = *from++;
  for (std::uint32_t* to = __bss_start; to < __bss_end;) *to++ = 0;
  turner::hal::cortex_m::paint_stack();
  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  turner::hal::cortex_m::semihost_exit(main() == 0);
}

// A pure virtual call cannot happen in correct code; if it does, stop loudly.
extern "C" void __cxa_pure_virtual() { fault(); }
