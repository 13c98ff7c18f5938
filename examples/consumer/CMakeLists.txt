# A project outside mppi-vs's build that uses the installed package:
#   cmake --install build/host-release --prefix /tmp/mppi_vs
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/mppi_vs
#   cmake --build /tmp/consumer && /tmp/consumer/ibvs_free_camera
cmake_minimum_required(VERSION 3.25)
project(mppi_vs_consumer LANGUAGES CXX)

find_package(mppi_vs 0.1 CONFIG REQUIRED)

# The bits depend on these flags; the package must bring them, not the consumer.
get_target_property(determinism_options mppi_vs::determinism INTERFACE_COMPILE_OPTIONS)
if(NOT "-ffp-contract=off" IN_LIST determinism_options)
  message(FATAL_ERROR "mppi_vs::determinism lacks -ffp-contract=off: ${determinism_options}")
endif()

add_executable(ibvs_free_camera ibvs_free_camera.cpp)
target_link_libraries(ibvs_free_camera PRIVATE mppi_vs::firmware)
target_compile_options(ibvs_free_camera PRIVATE -Wall -Wextra -Wpedantic -Werror)
