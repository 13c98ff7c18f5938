find_package(benchmark REQUIRED)

add_executable(bench_classical firmware/bench_classical.cpp)
target_link_libraries(bench_classical PRIVATE mppi_vs_firmware mppi_vs_warnings benchmark::benchmark_main)

add_executable(bench_mppi firmware/bench_mppi.cpp)
target_link_libraries(bench_mppi PRIVATE mppi_vs_platform mppi_vs_warnings benchmark::benchmark_main Threads::Threads)
