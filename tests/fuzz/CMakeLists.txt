# libFuzzer targets. Clang only: the fuzz preset builds them with
# ASan and UBSan; ctest runs each for a short time from its committed corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MPPI_VS_BUILD_FUZZ needs clang (use the fuzz preset)")
endif()
set(MPPI_VS_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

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
