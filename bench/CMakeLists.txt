find_package(benchmark REQUIRED)

add_executable(bench_classical firmware/bench_classical.cpp)
target_link_libraries(bench_classical PRIVATE mppi_vs_firmware mppi_vs_warnings benchmark::benchmark_main)

# The grid in three more files: as one, bench_mppi.cpp was the host build's
# longest job, the last 2 min of it on one core.
add_executable(bench_mppi firmware/bench_mppi.cpp firmware/bench_mppi_grid_ibvs.cpp firmware/bench_mppi_grid_3dvs.cpp
                          firmware/bench_mppi_grid_pbvs.cpp)
target_link_libraries(bench_mppi PRIVATE mppi_vs_platform mppi_vs_warnings benchmark::benchmark_main Threads::Threads)

add_executable(bench_episode_latency sim_host/bench_episode_latency.cpp)
target_link_libraries(bench_episode_latency PRIVATE mppi_vs_sim mppi_vs_warnings benchmark::benchmark_main)

add_executable(bench_joint_link platform/bench_joint_link.cpp)
target_link_libraries(bench_joint_link PRIVATE mppi_vs_platform mppi_vs_warnings benchmark::benchmark_main)

add_executable(bench_normal_table firmware/bench_normal_table.cpp)
target_link_libraries(bench_normal_table PRIVATE mppi_vs_firmware mppi_vs_warnings benchmark::benchmark_main)

add_executable(bench_frame_predictor firmware/bench_frame_predictor.cpp)
target_link_libraries(bench_frame_predictor PRIVATE mppi_vs_firmware mppi_vs_warnings benchmark::benchmark_main)
