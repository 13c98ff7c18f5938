# platform/: the ports (clock, feature sensor, velocity actuator) and their
# host and board implementations.
add_library(mppi_vs_platform INTERFACE)
target_include_directories(mppi_vs_platform INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mppi_vs_platform INTERFACE mppi_vs_firmware)

if(MPPI_VS_BOARD)
  add_subdirectory(board)
endif()
