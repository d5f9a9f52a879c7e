// Arm semihosting (the debugger's, or QEMU's, files and console) for the firmware under
// emulation: what a real board replaces with its camera's DMA and a UART.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mdock::firmware::semihosting {

// The command line the host gave (QEMU: -semihosting-config arg=... or -append), into buf
// (NUL-terminated); false when there is none or it does not fit.
bool CommandLine(char* buf, std::size_t size);

// A file on the host, opened for reading in binary; -1 when it cannot be opened.
int OpenRead(const char* path);
// Bytes read into buf (fewer at the end of the file); -1 on an error.
long Read(int handle, void* buf, std::size_t size);
// The file's length in bytes, -1 on an error.
long FileLength(int handle);
void Close(int handle);

// The console: standard output and standard error.
void WriteOut(const char* text, std::size_t size);
void WriteErr(const char* text, std::size_t size);
void WriteOut(const char* text);
void WriteErr(const char* text);

// Ends the program with this exit code (QEMU exits with it).
[[noreturn]] void Exit(int code);

}  // namespace mdock::firmware::semihosting
