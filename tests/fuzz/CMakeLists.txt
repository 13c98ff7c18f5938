# libFuzzer targets. Clang only: the host-asan preset builds them beside the
# sanitized host suite (ASan and UBSan on every library), and ctest runs each
# for a short time from its committed corpus (the fuzz preset: just these).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MPPI_VS_BUILD_FUZZ needs clang (use the host-asan preset)")
endif()
set(MPPI_VS_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

# libFuzzer steers by the coverage of the code under test: the parsers that
# fuzz_campaign_files reaches are in mppi_vs_sim, a library, so they get the
# coverage instrumentation too (fuzzer-no-link; the control loop, MPPI and
# C-IBVS of fuzz_frame_to_command are headers, compiled into the target).
# Only these sources: coverage of the whole library slowed the sanitized
# suite's closed-loop tests 1.6x (EarlyStop.*: 111 s against 69 s).
set(fuzzed_sources campaign_files.cpp campaign_report.cpp cli.cpp flag_parser.cpp task.cpp text_numbers.cpp)
list(TRANSFORM fuzzed_sources PREPEND ${PROJECT_SOURCE_DIR}/sim_host/src/)
set_source_files_properties(${fuzzed_sources} DIRECTORY ${PROJECT_SOURCE_DIR}/sim_host
                            PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

function(mppi_vs_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE ${ARGN} mppi_vs_warnings)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # Copy the corpus so that a ctest run never writes into the source tree.
  add_test(NAME fuzz.${name}
           COMMAND sh -c "rm -rf \"$1\" && cp -r \"$2\" \"$1\" && \"$0\" -max_total_time=$3 -print_final_stats=1 \"$1\""
                   $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name} ${corpus} ${MPPI_VS_FUZZ_SECONDS})
endfunction()

mppi_vs_add_fuzzer(fuzz_frame_to_command mppi_vs_platform)
mppi_vs_add_fuzzer(fuzz_campaign_files mppi_vs_sim)
