// Counts heap allocations made by this test binary (operator new and the C
// allocation functions), so a test can assert that a control step makes none.
#pragma once

#include <cstddef>

namespace mppi_vs::test {

/// Allocations since the program started (operator new, malloc, calloc, realloc).
std::size_t allocation_count();

}  // namespace mppi_vs::test
