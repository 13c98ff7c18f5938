# platform/: the ports (clock, feature sensor, velocity actuator) and their
# host and board implementations.
add_library(mppi_vs_platform INTERFACE)
target_include_directories(mppi_vs_platform INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mppi_vs_platform INTERFACE mppi_vs_firmware)
set_target_properties(mppi_vs_platform PROPERTIES EXPORT_NAME platform)

if(MPPI_VS_BOARD)
  add_subdirectory(board)
endif()
