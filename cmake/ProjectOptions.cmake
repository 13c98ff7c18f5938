# Compiler settings shared by every target.
#
# mppi_vs_warnings:    warnings are errors.
# mppi_vs_determinism: the floating-point contract that makes the same seed give
#                      the same bits on x86-64, aarch64 and Cortex-M7.
# mppi_vs_firmware_flags: what code that ships on the board is built with.

add_library(mppi_vs_warnings INTERFACE)
target_compile_options(mppi_vs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Clang's -Wconversion also warns on int -> size_t indexing, which GCC's
  # (the compiler of every shipped target) does not; the set stays GCC's.
  target_compile_options(mppi_vs_warnings INTERFACE -Wno-sign-conversion)
endif()

add_library(mppi_vs_determinism INTERFACE)
# No FMA contraction, no fast-math: + - * / sqrt are then exact IEEE operations
# on every target. Eigen's own SIMD kernels reorder sums and use FMA intrinsics,
# so they are off; the large-product GEMM path is disabled the same way on every
# target because it changes the bits and references free()/alloca.
target_compile_options(mppi_vs_determinism INTERFACE -ffp-contract=off -fno-math-errno)
set_target_properties(mppi_vs_determinism PROPERTIES EXPORT_NAME determinism)  # installed: it travels with the model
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

# Host SIMD level. The rollouts run one sample per SIMD lane with the same
# IEEE operations in every lane, and -ffp-contract=off keeps FMA out, so
# every level gives the same bits (the cross-target hash test checks it);
# wider vectors only run more samples at once. auto picks the widest level
# the build machine runs.
if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(MPPI_VS_HOST_ARCH "auto" CACHE STRING "x86-64 level of the host build: auto, x86-64, x86-64-v3, x86-64-v4")
  if(MPPI_VS_HOST_ARCH STREQUAL "auto")
    include(CheckCXXSourceRuns)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }" MPPI_VS_CPU_AVX512F)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" MPPI_VS_CPU_AVX2)
    if(MPPI_VS_CPU_AVX512F)
      set(mppi_vs_arch x86-64-v4)
    elseif(MPPI_VS_CPU_AVX2)
      set(mppi_vs_arch x86-64-v3)
    else()
      set(mppi_vs_arch x86-64)
    endif()
  else()
    set(mppi_vs_arch ${MPPI_VS_HOST_ARCH})
  endif()
  message(STATUS "mppi_vs: host build for -march=${mppi_vs_arch}")
  add_compile_options(-march=${mppi_vs_arch})
endif()
