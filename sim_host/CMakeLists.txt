# sim_host/: the simulated world (Afma6 gantry, camera) and the PC programs.
add_library(mppi_vs_sim STATIC src/robot_sim.cpp src/camera_sim.cpp src/task.cpp src/episode.cpp src/report.cpp
  src/controllers.cpp src/controllers_mppi.cpp src/controllers_mppi_ibvs.cpp src/controllers_mppi_3dvs.cpp
  src/controllers_mppi_pbvs.cpp src/scenario_recorder.cpp src/cli.cpp src/cli_help.cpp
  src/campaign_files.cpp src/campaign_report.cpp src/campaign_table.cpp src/qemu_op_count.cpp src/text_numbers.cpp src/flag_parser.cpp
  src/board_link.cpp src/board_compare.cpp)
find_package(Threads REQUIRED)
# Host side only: the command lines (CLI11) and the JSON lines (nlohmann-json).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
target_include_directories(mppi_vs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mppi_vs_sim PUBLIC mppi_vs_platform mppi_vs_scenario Threads::Threads PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
                      mppi_vs_warnings)

add_executable(mppi_vs_sim_exe src/main.cpp)
set_target_properties(mppi_vs_sim_exe PROPERTIES OUTPUT_NAME mppi_vs_sim)
target_link_libraries(mppi_vs_sim_exe PRIVATE mppi_vs_sim mppi_vs_warnings)

add_executable(mppi_vs_gen_scenario src/gen_scenario.cpp)
target_link_libraries(mppi_vs_gen_scenario PRIVATE mppi_vs_sim mppi_vs_warnings)

# The campaign: data files under data/campaign/, found by default
# in the source tree.
add_executable(mppi_vs_campaign src/campaign_main.cpp src/campaign_cli.cpp)
target_compile_definitions(mppi_vs_campaign PRIVATE MPPI_VS_CAMPAIGN_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/campaign")
target_link_libraries(mppi_vs_campaign PRIVATE mppi_vs_sim mppi_vs_warnings)

add_executable(mppi_vs_gen_poses src/gen_poses.cpp)
target_link_libraries(mppi_vs_gen_poses PRIVATE mppi_vs_sim mppi_vs_warnings)

# The figures (SVG, no plotting dependency).
add_executable(mppi_vs_plot src/plot_main.cpp src/svg_plot.cpp)
target_link_libraries(mppi_vs_plot PRIVATE mppi_vs_sim CLI11::CLI11 mppi_vs_warnings)  # subcommands: CLI11 itself

# The Cortex-M7 cycle budget from a QEMU exec log (scripts/m7-cycle-budget.sh).
add_executable(mppi_vs_m7_cycles src/m7_cycles_main.cpp)
target_link_libraries(mppi_vs_m7_cycles PRIVATE mppi_vs_sim mppi_vs_warnings)

# The joint controller's byte stream for the board's joint-link image
# (platform/board: board.joint_link_over_uart).
add_executable(mppi_vs_joint_link_stream src/joint_link_stream_main.cpp)
target_link_libraries(mppi_vs_joint_link_stream PRIVATE mppi_vs_sim mppi_vs_warnings)
