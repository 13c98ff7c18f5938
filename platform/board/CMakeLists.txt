# The board side of the platform: startup, linker scripts, and the firmware
# images that run under QEMU's mps2-an500 (Cortex-M7).
add_library(mppi_vs_board_startup OBJECT startup.cpp)
target_link_libraries(mppi_vs_board_startup PRIVATE mppi_vs_firmware_flags)

# Link-time proof of no heap: every allocation function is wrapped and no
# __wrap_ symbol exists, so any reference to them fails the link.
set(MPPI_VS_NO_HEAP_LINK
    -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=memalign
    -Wl,--wrap=_Znwj,--wrap=_Znaj,--wrap=_ZdlPv,--wrap=_ZdaPv,--wrap=_ZdlPvj,--wrap=_ZdaPvj)

# An image from one source file, with its stack and footprint checks.
function(mppi_vs_build_image name source linker_script)
  add_executable(${name} ${source} $<TARGET_OBJECTS:mppi_vs_board_startup>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_compile_definitions(${name} PRIVATE ${ARGN})
  # Every frame bounded and under 4 KiB, else the build fails.
  target_compile_options(${name} PRIVATE -fstack-usage -Wstack-usage=4096)
  target_link_libraries(${name} PRIVATE mppi_vs_platform mppi_vs_scenario mppi_vs_firmware_flags)
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/${linker_script} ${MPPI_VS_NO_HEAP_LINK}
                      -Wl,--print-memory-usage -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  add_test(NAME board.${name}.stack_usage
           COMMAND ${CMAKE_COMMAND} -DSU_FILE=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${name}.dir/${source}.su
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/stack_report.cmake)
  add_test(NAME board.${name}.footprint COMMAND ${CMAKE_SIZE} -A $<TARGET_FILE:${name}>)
endfunction()

# A scenario image (scenario_image.cpp), run under QEMU: it must print MATCH.
function(mppi_vs_add_image name linker_script)
  mppi_vs_build_image(${name} scenario_image.cpp ${linker_script} ${ARGN})
  add_test(NAME board.${name} COMMAND ${name})
  set_tests_properties(board.${name} PROPERTIES PASS_REGULAR_EXPRESSION "MATCH"
                        FAIL_REGULAR_EXPRESSION "MISMATCH;FAULT;status=([^o]|o[^k])")
endfunction()

mppi_vs_add_image(mppi_vs_image_embedded mps2_an500_budget.ld)
mppi_vs_add_image(mppi_vs_image_paper mps2_an500_full.ld MPPI_VS_IMAGE_PAPER)
mppi_vs_add_image(mppi_vs_image_joint_term mps2_an500_budget.ld MPPI_VS_IMAGE_JOINT_TERM)
mppi_vs_add_image(mppi_vs_image_default mps2_an500_budget.ld MPPI_VS_IMAGE_DEFAULT)
mppi_vs_add_image(mppi_vs_image_k100 mps2_an500_budget.ld MPPI_VS_IMAGE_K100)
mppi_vs_add_image(mppi_vs_image_sweep mps2_an500_full.ld MPPI_VS_IMAGE_SWEEP)
# Joints over UART0 (interrupt-driven); it needs the joint controller's byte
# stream, which the host build writes (board.joint_link_over_uart below).
mppi_vs_build_image(mppi_vs_image_joint_link joint_link_image.cpp mps2_an500_budget.ld)
# The product: the board configuration's control loop on its own ports
# (features over UART1, joints and commands over UART0); the host drives it
# in lockstep (mppi_vs_sim --board, docs/targets.md).
mppi_vs_build_image(mppi_vs_image_board board_image.cpp mps2_an500_budget.ld)
# The same with a 4 ms budget, below its step's 8.8 ms: every step overruns (board.in_the_loop_deadline_fallback).
mppi_vs_build_image(mppi_vs_image_board_tight board_image.cpp mps2_an500_budget.ld MPPI_VS_BOARD_BUDGET_NS=4000000)

# The proof works: an object that calls malloc must not link with the same flags.
add_executable(no_heap_canary EXCLUDE_FROM_ALL no_heap_canary.cpp $<TARGET_OBJECTS:mppi_vs_board_startup>)
target_link_options(no_heap_canary PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500_budget.ld ${MPPI_VS_NO_HEAP_LINK})
add_test(NAME board.no_heap_link_fails_on_malloc
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target no_heap_canary)
set_tests_properties(board.no_heap_link_fails_on_malloc PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to .__wrap_malloc")
add_test(NAME board.images_reference_no_allocator
         COMMAND sh -c "! ${CMAKE_NM} \"$0\" \"$@\" | grep -E ' (U|T) (malloc|free|calloc|realloc|_Znwj|_Znaj)$'"
                 $<TARGET_FILE:mppi_vs_image_embedded> $<TARGET_FILE:mppi_vs_image_paper>
                 $<TARGET_FILE:mppi_vs_image_joint_term> $<TARGET_FILE:mppi_vs_image_default>
                 $<TARGET_FILE:mppi_vs_image_k100> $<TARGET_FILE:mppi_vs_image_sweep>
                 $<TARGET_FILE:mppi_vs_image_joint_link> $<TARGET_FILE:mppi_vs_image_board>
                 $<TARGET_FILE:mppi_vs_image_board_tight>)

# The cross-target check: needs the host-release, aarch64 and m7 preset builds.
option(MPPI_VS_CROSS_HASH_CHECK "Compare the command hashes of the x86-64, aarch64 and M7 builds" OFF)
if(MPPI_VS_CROSS_HASH_CHECK)
  add_test(NAME board.hashes_identical_on_x86_64_aarch64_m7 COMMAND bash ${PROJECT_SOURCE_DIR}/.ci/compare-hashes.sh)
  set_tests_properties(board.hashes_identical_on_x86_64_aarch64_m7 PROPERTIES DEPENDS "board.mppi_vs_image_embedded;board.mppi_vs_image_paper;board.mppi_vs_image_joint_term;board.mppi_vs_image_default;board.mppi_vs_image_k100;board.mppi_vs_image_sweep")
  # The joint-link image with the host's stream on its UART.
  add_test(NAME board.joint_link_over_uart
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_joint_link_image.sh
                   ${PROJECT_SOURCE_DIR}/build/host-release/sim_host/mppi_vs_joint_link_stream
                   $<TARGET_FILE:mppi_vs_image_joint_link> ${CMAKE_CURRENT_BINARY_DIR}/joint_link)
  set_tests_properties(board.joint_link_over_uart PROPERTIES PASS_REGULAR_EXPRESSION "BOARD_OUTPUT_OK"
                        FAIL_REGULAR_EXPRESSION "MISMATCH;FAULT;status=([^o]|o[^k])")
  # The board in the loop: the product image servoing the host's simulated
  # Afma6 through its links, with the host's command bits, on task #113 and
  # three campaign poses; its deadline fallback; 1 % of the frames lost on the line.
  set(sim ${PROJECT_SOURCE_DIR}/build/host-release/sim_host/mppi_vs_sim)
  set(poses ${PROJECT_SOURCE_DIR}/sim_host/data/campaign/poses.csv)
  add_test(NAME board.in_the_loop_identical_to_the_host
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_board_in_the_loop.sh identical ${sim}
                   $<TARGET_FILE:mppi_vs_image_board> ${poses} 113 1 2 3)
  add_test(NAME board.in_the_loop_under_camera_faults_identical_to_the_host
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_board_in_the_loop.sh camerafaults ${sim}
                   $<TARGET_FILE:mppi_vs_image_board> ${poses} 113)
  add_test(NAME board.in_the_loop_deadline_fallback
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_board_in_the_loop.sh deadline ${sim}
                   $<TARGET_FILE:mppi_vs_image_board_tight> ${poses} 113)
  add_test(NAME board.in_the_loop_line_faults
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_board_in_the_loop.sh linkfaults ${sim}
                   $<TARGET_FILE:mppi_vs_image_board> ${poses} 113)
  set_tests_properties(board.in_the_loop_identical_to_the_host board.in_the_loop_under_camera_faults_identical_to_the_host
                       board.in_the_loop_deadline_fallback
                       board.in_the_loop_line_faults PROPERTIES
                       PASS_REGULAR_EXPRESSION "BOARD_IN_THE_LOOP_OK" FAIL_REGULAR_EXPRESSION "MISMATCH;FAULT")
endif()
