# model/: pure geometry and kinematics. No clock, no RNG, no I/O.
# Header-only and templated on the scalar; the firmware library instantiates it
# for float under the firmware flags, the tests for double.
add_library(mppi_vs_model INTERFACE)
target_include_directories(mppi_vs_model INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mppi_vs_model INTERFACE Eigen3::Eigen mppi_vs_determinism)
target_compile_features(mppi_vs_model INTERFACE cxx_std_17)
set_target_properties(mppi_vs_model PROPERTIES EXPORT_NAME model)
