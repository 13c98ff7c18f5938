// Counts heap allocations made by this test binary (operator new and the C
// allocation functions), so a test can assert that a control step makes none.
#pragma once

#include <cstddef>

// GCC says ASan is on with __SANITIZE_ADDRESS__, clang (the host-asan
// preset's compiler) with __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define MPPI_VS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MPPI_VS_TEST_ASAN 1
#endif
#endif

namespace mppi_vs::test {

/// Allocations since the program started (operator new, malloc, calloc, realloc).
std::size_t allocation_count();

}  // namespace mppi_vs::test
