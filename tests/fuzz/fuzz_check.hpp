// The fuzz targets' check: a failed check names itself on stderr, then traps
// (libFuzzer saves the input that did it).
#pragma once

#include <cstdio>

#define FUZZ_CHECK(cond)                                                          \
  do {                                                                            \
    if (!(cond)) {                                                                \
      std::fprintf(stderr, "fuzz check failed: %s (line %d)\n", #cond, __LINE__); \
      __builtin_trap();                                                           \
    }                                                                             \
  } while (0)
