cmake_minimum_required(VERSION 3.25)
project(mppi_vs LANGUAGES CXX VERSION 0.1.0)

# Layers, each a CMake target whose links enforce the dependency direction
#   model  <-  firmware  <-  platform  <-  sim_host
# model/ and firmware/ are what ships on the board; they build with
# -fno-exceptions -fno-rtti and must not allocate after start-up.

option(MPPI_VS_BUILD_TESTS "Build the unit tests" ON)
option(MPPI_VS_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(MPPI_VS_BUILD_SIM "Build the host simulator (sim_host/)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/ProjectOptions.cmake)

add_subdirectory(model)
add_subdirectory(firmware)
add_subdirectory(platform)
if(MPPI_VS_BUILD_SIM)
  add_subdirectory(sim_host)
endif()

if(MPPI_VS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MPPI_VS_BUILD_BENCH AND MPPI_VS_BUILD_SIM)
  add_subdirectory(bench)
endif()
