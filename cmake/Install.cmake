# `cmake --install`: the headers of model/, firmware/ and platform/, the
# firmware library and a package config, so that another CMake project can
#   find_package(mppi_vs 0.1 CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE mppi_vs::firmware)   # or mppi_vs::model, mppi_vs::platform
# The targets carry mppi_vs::determinism (-ffp-contract=off -fno-math-errno
# and Eigen's configuration), so a consumer cannot drop the flags the bits
# depend on. The library is built for this build's -march level (see
# ProjectOptions.cmake; MPPI_VS_HOST_ARCH=x86-64 for a package that runs on
# any x86-64). examples/consumer/ is a project that uses the installed package.
include(CMakePackageConfigHelpers)

set(mppi_vs_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mppi_vs)
install(TARGETS mppi_vs_determinism mppi_vs_model mppi_vs_firmware mppi_vs_platform
        EXPORT mppi_vs_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY model/include/ firmware/include/ platform/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mppi_vs_targets NAMESPACE mppi_vs:: FILE mppi_vsTargets.cmake DESTINATION ${mppi_vs_cmake_dir})
configure_package_config_file(cmake/mppi_vsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mppi_vsConfig.cmake
                              INSTALL_DESTINATION ${mppi_vs_cmake_dir})
# 0.x: a minor version may change the API, so only the same minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mppi_vsConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mppi_vsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mppi_vsConfigVersion.cmake
        DESTINATION ${mppi_vs_cmake_dir})
