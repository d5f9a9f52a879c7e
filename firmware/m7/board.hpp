// What the firmware needs of its board: a cycle timer, the stack's high-water mark, and a
// heap that start-up may use and nothing after it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mdock::firmware {

// SysTick on the processor clock, extended to 64 bits by its wrap interrupt. Under
// qemu-system-arm -icount shift=0 the clock runs at 25 MHz of virtual time while one
// instruction takes 1 ns, so one tick is 40 instructions (kInstructionsPerTick).
std::uint64_t Ticks();
inline constexpr std::uint64_t kTicksPerSecond = 25'000'000;
inline constexpr std::uint64_t kInstructionsPerTick = 40;

// Bytes of the stack ever written (painted at reset, read back now).
std::size_t StackUsedBytes();
std::size_t StackSizeBytes();

// Start-up is over: from now on any heap allocation stops the firmware (exit 3) with a
// line naming it. HeapUsedBytes: what start-up took.
void SealHeap();
std::size_t HeapUsedBytes();

// Bad input or configuration: one line on stderr, exit code 2.
[[noreturn]] void Fail(const char* message);
// The same for a file: "PATH: what", formatted on the stack (no heap after start-up).
[[noreturn]] void FailAt(const char* path, const char* what);

}  // namespace mdock::firmware
