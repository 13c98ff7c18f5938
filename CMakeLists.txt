cmake_minimum_required(VERSION 3.25)
project(mppi_vs LANGUAGES C CXX VERSION 0.1.0)

# Layers, each a CMake target whose links enforce the dependency direction
#   model  <-  firmware  <-  platform  <-  sim_host
# model/ and firmware/ are what ships on the board; they build with
# -fno-exceptions -fno-rtti and must not allocate after start-up.

# Cross builds (toolchain/) compile only what ships plus its tests.
if(CMAKE_CROSSCOMPILING)
  set(host_only OFF)
else()
  set(host_only ON)
endif()
if(MPPI_VS_BOARD)
  set(unit_tests OFF)  # on the bare-metal board the tests are the firmware images
else()
  set(unit_tests ON)
endif()
option(MPPI_VS_BUILD_TESTS "Build the GoogleTest unit tests" ${unit_tests})
option(MPPI_VS_BUILD_BENCH "Build the Google Benchmark suites" ${host_only})
option(MPPI_VS_BUILD_SIM "Build the host simulator (sim_host/)" ${host_only})
option(MPPI_VS_BUILD_FUZZ "Build the libFuzzer targets (clang only; tests/fuzz/)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(cmake/ProjectOptions.cmake)

enable_testing()
add_subdirectory(model)
add_subdirectory(firmware)
add_subdirectory(platform)
add_subdirectory(tests/scenario)  # verification fixtures: the board images, tests and sim tools replay them
if(MPPI_VS_BUILD_SIM)
  add_subdirectory(sim_host)
endif()

if(MPPI_VS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MPPI_VS_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MPPI_VS_BUILD_BENCH AND MPPI_VS_BUILD_SIM)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
