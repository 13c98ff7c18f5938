#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(MPPI_VS_TEST_ASAN)
// Under AddressSanitizer the allocator is ASan's: count through its hooks,
// which see malloc, calloc, realloc and operator new alike.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
std::atomic<std::size_t> g_allocations{0};
void on_malloc(const volatile void*, std::size_t) { ++g_allocations; }
void on_free(const volatile void*) {}
const int g_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace

namespace mppi_vs::test {
std::size_t allocation_count() { return g_installed ? g_allocations.load() : 0; }
}  // namespace mppi_vs::test

#else

extern "C" {
// glibc's own entry points, which the counting operators forward to.
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<std::size_t> g_allocations{0};
}

namespace mppi_vs::test {
std::size_t allocation_count() { return g_allocations.load(); }
}  // namespace mppi_vs::test

// glibc lets a program interpose the C allocator; forward to its internals.
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  ++g_allocations;
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif  // MPPI_VS_TEST_ASAN
