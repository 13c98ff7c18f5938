# firmware/: what ships on the board. Built with the firmware flags
# (-fno-exceptions -fno-rtti, warnings as errors, deterministic FP).
add_library(mppi_vs_firmware STATIC src/instantiate.cpp)
target_include_directories(mppi_vs_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mppi_vs_firmware PUBLIC mppi_vs_model PRIVATE mppi_vs_firmware_flags)
