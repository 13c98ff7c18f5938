# Compiler settings shared by every target.
#
# mppi_vs_warnings:    warnings are errors.
# mppi_vs_determinism: the floating-point contract that makes the same seed give
#                      the same bits on x86-64, aarch64 and Cortex-M7.
# mppi_vs_firmware_flags: what code that ships on the board is built with.

add_library(mppi_vs_warnings INTERFACE)
target_compile_options(mppi_vs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror)

add_library(mppi_vs_determinism INTERFACE)
# No FMA contraction, no fast-math: + - * / sqrt are then exact IEEE operations
# on every target. Eigen's own SIMD kernels reorder sums and use FMA intrinsics,
# so they are off; the large-product GEMM path is disabled the same way on every
# target because it changes the bits and references free()/alloca.
target_compile_options(mppi_vs_determinism INTERFACE -ffp-contract=off -fno-math-errno)
target_compile_definitions(mppi_vs_determinism INTERFACE
  EIGEN_DONT_VECTORIZE
  EIGEN_MAX_STATIC_ALIGN_BYTES=0
  EIGEN_GEMM_TO_COEFFBASED_THRESHOLD=100000
  EIGEN_MPL2_ONLY)

add_library(mppi_vs_firmware_flags INTERFACE)
target_compile_options(mppi_vs_firmware_flags INTERFACE -fno-exceptions -fno-rtti)
target_link_libraries(mppi_vs_firmware_flags INTERFACE mppi_vs_warnings)

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  if(NOT Eigen3_FOUND)
    # Cross builds: find_package does not search the host's prefix.
    add_library(Eigen3::Eigen INTERFACE IMPORTED)
    set_target_properties(Eigen3::Eigen PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)
  endif()
endif()
