# tests/scenario/: verification fixtures, not platform code. The recorded
# scenario of task #113 (task113.inc, written by mppi_vs_gen_scenario), the
# controller configurations that the firmware images, the host and aarch64
# tests and the benchmarks replay it with, the scheme sweep and the joint
# link's byte stream. Used by tests/, the board images (platform/board) and
# the sim_host tools that write or check them; not installed.
add_library(mppi_vs_scenario INTERFACE)
target_include_directories(mppi_vs_scenario INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mppi_vs_scenario INTERFACE mppi_vs_platform)
