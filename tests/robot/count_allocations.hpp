// Counts the heap allocations a test binary makes while counting is on (the robots' Step
// must make none). Replaces the global operator new: include it in one file per binary.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace mdock::testing {

inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};

// Counts the allocations of what runs while it lives.
class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

}  // namespace mdock::testing

void* operator new(std::size_t n) {
  if (mdock::testing::g_counting) ++mdock::testing::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's buffer is one): a sanitizer's runtime replaces
// every form it is not given, and its nothrow new then meets the free of this delete.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (mdock::testing::g_counting) ++mdock::testing::g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
