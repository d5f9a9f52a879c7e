// The C and C++ run-time the firmware links instead of newlib's and libstdc++'s
// operating-system and exception parts: a heap for start-up only, operator new without
// exceptions, and the library's throw helpers as fatal errors (so that no exception or
// RTTI code is linked: tools/firmware_link_check.py checks the image).
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include <sys/time.h>

#include "board.hpp"
#include "semihosting.hpp"

extern "C" {
extern char __heap_start__, __heap_end__;
}

namespace {

char* g_heap_top = &__heap_start__;
bool g_heap_sealed = false;

[[noreturn]] void HeapAfterStartUp(const char* what) {
  mdock::firmware::semihosting::WriteErr("mdock_child_m7: heap used after start-up (");
  mdock::firmware::semihosting::WriteErr(what);
  mdock::firmware::semihosting::WriteErr(")\n");
  mdock::firmware::semihosting::Exit(3);
}

}  // namespace

namespace mdock::firmware {

void SealHeap() { g_heap_sealed = true; }
std::size_t HeapUsedBytes() { return static_cast<std::size_t>(g_heap_top - &__heap_start__); }

void Fail(const char* message) {
  semihosting::WriteErr("mdock_child_m7: ");
  semihosting::WriteErr(message);
  semihosting::WriteErr("\n");
  semihosting::Exit(2);
}

void FailAt(const char* path, const char* what) {
  char message[512];
  std::snprintf(message, sizeof message, "%s: %s", path, what);
  Fail(message);
}

}  // namespace mdock::firmware

extern "C" {

// newlib's malloc grows its arena through _sbrk.
void* _sbrk(std::ptrdiff_t increment) {
  if (g_heap_sealed) HeapAfterStartUp("sbrk");
  if (increment > &__heap_end__ - g_heap_top) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  char* previous = g_heap_top;
  g_heap_top += increment;
  return previous;
}

// The allocator's entry points, wrapped at link time (-Wl,--wrap=...): each refuses once
// the heap is sealed, whoever calls it.
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __real__malloc_r(struct _reent*, std::size_t);
void* __wrap_malloc(std::size_t n) {
  if (g_heap_sealed) HeapAfterStartUp("malloc");
  return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t size) {
  if (g_heap_sealed) HeapAfterStartUp("calloc");
  return __real_calloc(n, size);
}
void* __wrap_realloc(void* p, std::size_t n) {
  if (g_heap_sealed) HeapAfterStartUp("realloc");
  return __real_realloc(p, n);
}
void* __wrap__malloc_r(struct _reent* r, std::size_t n) {
  if (g_heap_sealed) HeapAfterStartUp("_malloc_r");
  return __real__malloc_r(r, n);
}

void abort() {
  mdock::firmware::semihosting::WriteErr("mdock_child_m7: abort\n");
  mdock::firmware::semihosting::Exit(134);
}

// Pure virtual call, and the system calls newlib's stdio names: the firmware writes
// through semihosting directly, and has no files of its own (-nostartfiles: no _init).
void __cxa_pure_virtual() { abort(); }
// Static objects register their destructors against it (the firmware never exits to run them).
void* __dso_handle = nullptr;
void _init() {}
void _fini() {}
void _exit(int code) { mdock::firmware::semihosting::Exit(code); }
int _kill(int, int) { return -1; }
int _getpid() { return 1; }
int _write(int fd, const char* buf, int n) {
  if (fd == 1) mdock::firmware::semihosting::WriteOut(buf, static_cast<std::size_t>(n));
  if (fd == 2) mdock::firmware::semihosting::WriteErr(buf, static_cast<std::size_t>(n));
  return fd == 1 || fd == 2 ? n : -1;
}
// The C++ clocks (steady_clock, the detector's time_us) run on SysTick.
int _gettimeofday(struct timeval* tv, void*) {
  const std::uint64_t ticks = mdock::firmware::Ticks();
  if (tv != nullptr) {
    tv->tv_sec = static_cast<time_t>(ticks / mdock::firmware::kTicksPerSecond);
    tv->tv_usec = static_cast<suseconds_t>((ticks % mdock::firmware::kTicksPerSecond) * 1000000 /
                                           mdock::firmware::kTicksPerSecond);
  }
  return 0;
}
int _read(int, char*, int) { return -1; }
int _close(int) { return -1; }
int _lseek(int, int, int) { return -1; }
int _fstat(int, void*) { return -1; }
int _isatty(int fd) { return fd <= 2; }

}  // extern "C"

void* operator new(std::size_t n) {
  void* p = std::malloc(n != 0 ? n : 1);
  if (p == nullptr) mdock::firmware::Fail("out of memory at start-up");
  return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return std::malloc(n ? n : 1); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
