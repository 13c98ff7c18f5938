# sim_host/: the simulated world (Afma6 gantry, camera) and the PC programs.
add_library(mppi_vs_sim STATIC src/robot_sim.cpp src/camera_sim.cpp src/episode.cpp src/report.cpp
  src/controllers.cpp src/controllers_mppi.cpp src/scenario_recorder.cpp)
find_package(Threads REQUIRED)
target_include_directories(mppi_vs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mppi_vs_sim PUBLIC mppi_vs_platform Threads::Threads PRIVATE mppi_vs_warnings)

add_executable(mppi_vs_sim_exe src/main.cpp src/cli.cpp)
set_target_properties(mppi_vs_sim_exe PROPERTIES OUTPUT_NAME mppi_vs_sim)
target_link_libraries(mppi_vs_sim_exe PRIVATE mppi_vs_sim mppi_vs_warnings)

add_executable(mppi_vs_gen_scenario src/gen_scenario.cpp)
target_link_libraries(mppi_vs_gen_scenario PRIVATE mppi_vs_sim mppi_vs_warnings)
