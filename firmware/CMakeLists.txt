# firmware/: what ships on the board. Built with the firmware flags
# (-fno-exceptions -fno-rtti, warnings as errors, deterministic FP).
add_library(mppi_vs_firmware STATIC src/instantiate.cpp)
target_include_directories(mppi_vs_firmware PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The flags are the library's own build's: an installed consumer gets the
# determinism flags (through the model) but chooses its own warnings.
target_link_libraries(mppi_vs_firmware PUBLIC mppi_vs_model PRIVATE $<BUILD_INTERFACE:mppi_vs_firmware_flags>)
set_target_properties(mppi_vs_firmware PROPERTIES EXPORT_NAME firmware)
