// Reset, the vector table and SysTick of a Cortex-M7, for the child's firmware.
#include <cstdint>
#include <cstring>

#include "board.hpp"
#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load__, __data_start__, __data_end__, __bss_start__, __bss_end__;
extern std::uint32_t __stack_limit__, __stack_top__;
void __libc_init_array();
int FirmwareMain();
void Reset_Handler();
void FaultHandler();
void SysTickHandler();
}

namespace {

constexpr std::uint32_t kStackPaint = 0xC0FFEE11u;
volatile std::uint32_t g_tick_wraps = 0;

// System control registers (Armv7-M Architecture Reference Manual, B3.2 and B3.3).
volatile std::uint32_t& Reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
constexpr std::uintptr_t kCpacr = 0xE000ED88, kSystCsr = 0xE000E010, kSystRvr = 0xE000E014,
                         kSystCvr = 0xE000E018;
constexpr std::uint32_t kSysTickReload = 0x00FFFFFF;

void StartSysTick() {
  Reg(kSystRvr) = kSysTickReload;
  Reg(kSystCvr) = 0;
  Reg(kSystCsr) = 0x7;  // processor clock, interrupt on wrap, enabled
}

}  // namespace

// Armv7-M: word 0 the initial stack pointer, then the exception handlers.
__attribute__((section(".vectors"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top__),
    Reset_Handler,
    FaultHandler,  // NMI
    FaultHandler,  // HardFault
    FaultHandler,  // MemManage
    FaultHandler,  // BusFault
    FaultHandler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    FaultHandler,  // SVCall
    FaultHandler,  // DebugMonitor
    nullptr,
    FaultHandler,  // PendSV
    SysTickHandler,
};

extern "C" void SysTickHandler() { g_tick_wraps = g_tick_wraps + 1; }

extern "C" void FaultHandler() {
  mdock::firmware::semihosting::WriteErr(
      "mdock_child_m7: fault (bad memory access or instruction)\n");
  mdock::firmware::semihosting::Exit(4);
}

// The FPU is enabled before any C++ runs (the compiler may use its registers anywhere).
extern "C" __attribute__((naked)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b ResetInC\n");
}

extern "C" __attribute__((used)) void ResetInC() {
  std::uint32_t* src = &__data_load__;
  for (std::uint32_t* dst = &__data_start__; dst < &__data_end__;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0;
  // Paint the stack below this frame, so that StackUsedBytes can find the deepest write.
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &__stack_limit__; p < sp - 16; ++p) *p = kStackPaint;
  StartSysTick();
  __libc_init_array();
  mdock::firmware::semihosting::Exit(FirmwareMain());
}

namespace mdock::firmware {

std::uint64_t Ticks() {
  std::uint32_t wraps, count;
  do {
    wraps = g_tick_wraps;
    count = Reg(kSystCvr);
  } while (wraps != g_tick_wraps);
  return (static_cast<std::uint64_t>(wraps) << 24) + (kSysTickReload - count);
}

std::size_t StackSizeBytes() {
  return reinterpret_cast<std::uintptr_t>(&__stack_top__) -
         reinterpret_cast<std::uintptr_t>(&__stack_limit__);
}

std::size_t StackUsedBytes() {
  const std::uint32_t* p = &__stack_limit__;
  while (p < &__stack_top__ && *p == kStackPaint) ++p;
  return reinterpret_cast<std::uintptr_t>(&__stack_top__) - reinterpret_cast<std::uintptr_t>(p);
}

}  // namespace mdock::firmware
