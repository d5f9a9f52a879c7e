#include "semihosting.hpp"

#include <cstring>

namespace mdock::firmware::semihosting {

namespace {

// Operation numbers of the Arm semihosting specification.
enum Op : std::uint32_t {
  kOpen = 0x01,
  kClose = 0x02,
  kWrite = 0x05,
  kRead = 0x06,
  kFileLength = 0x0C,
  kGetCommandLine = 0x15,
  kExitExtended = 0x20,
};
constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

std::uintptr_t Call(std::uint32_t op, const void* args) {
  register std::uintptr_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = args;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

int OpenConsole(std::uint32_t mode) {  // ":tt" with mode 4 is stdout, 8 stderr
  const std::uintptr_t args[3] = {reinterpret_cast<std::uintptr_t>(":tt"), mode, 3};
  return static_cast<int>(Call(kOpen, args));
}

int Console(bool error) {
  static int out = -1, err = -1;
  int& h = error ? err : out;
  if (h < 0) h = OpenConsole(error ? 8 : 4);
  return h;
}

}  // namespace

bool CommandLine(char* buf, std::size_t size) {
  std::uintptr_t args[2] = {reinterpret_cast<std::uintptr_t>(buf), size};
  if (Call(kGetCommandLine, args) != 0) return false;
  buf[size - 1] = '\0';
  return true;
}

int OpenRead(const char* path) {
  const std::uintptr_t args[3] = {reinterpret_cast<std::uintptr_t>(path), 1 /* "rb" */,
                                  std::strlen(path)};
  return static_cast<int>(Call(kOpen, args));
}

long Read(int handle, void* buf, std::size_t size) {
  const std::uintptr_t args[3] = {static_cast<std::uintptr_t>(handle),
                                  reinterpret_cast<std::uintptr_t>(buf), size};
  const std::uintptr_t not_read = Call(kRead, args);
  if (not_read > size) return -1;
  return static_cast<long>(size - not_read);
}

long FileLength(int handle) {
  const std::uintptr_t args[1] = {static_cast<std::uintptr_t>(handle)};
  return static_cast<long>(static_cast<std::intptr_t>(Call(kFileLength, args)));
}

void Close(int handle) {
  const std::uintptr_t args[1] = {static_cast<std::uintptr_t>(handle)};
  Call(kClose, args);
}

namespace {
void Write(bool error, const char* text, std::size_t size) {
  const std::uintptr_t args[3] = {static_cast<std::uintptr_t>(Console(error)),
                                  reinterpret_cast<std::uintptr_t>(text), size};
  Call(kWrite, args);
}
}  // namespace

void WriteOut(const char* text, std::size_t size) { Write(false, text, size); }
void WriteErr(const char* text, std::size_t size) { Write(true, text, size); }
void WriteOut(const char* text) { WriteOut(text, std::strlen(text)); }
void WriteErr(const char* text) { WriteErr(text, std::strlen(text)); }

void Exit(int code) {
  const std::uintptr_t args[2] = {kApplicationExit, static_cast<std::uintptr_t>(code)};
  Call(kExitExtended, args);
  for (;;) {
  }
}

}  // namespace mdock::firmware::semihosting
