if(CMAKE_CROSSCOMPILING)
  # Debian ships GoogleTest as sources: build them with the cross compiler.
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# One test binary per layer, mirroring the sources.
function(mppi_vs_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main mppi_vs_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

mppi_vs_add_test(test_model
  model/test_math.cpp model/test_pose.cpp model/test_interaction.cpp model/test_afma6.cpp model/test_pinv.cpp
  model/test_lane_math.cpp)
target_link_libraries(test_model PRIVATE mppi_vs_model)

mppi_vs_add_test(test_firmware firmware/test_classical.cpp firmware/test_no_alloc.cpp firmware/alloc_counter.cpp
  firmware/test_bad_input.cpp firmware/test_frame_predictor.cpp firmware/test_response_model.cpp
  firmware/test_mppi.cpp firmware/test_mppi_proposals.cpp firmware/test_pbvs_lanes.cpp
  firmware/test_model_terms.cpp)
target_link_libraries(test_firmware PRIVATE mppi_vs_platform)
target_link_libraries(test_firmware PRIVATE mppi_vs_firmware)

mppi_vs_add_test(test_platform platform/test_scenario.cpp platform/test_joint_link.cpp platform/test_link_velocity_actuator.cpp
  platform/test_feature_link.cpp
  platform/test_byte_ring.cpp
  platform/test_cmsdk_uart.cpp)
target_link_libraries(test_platform PRIVATE mppi_vs_platform mppi_vs_scenario)

if(MPPI_VS_BUILD_SIM)
  mppi_vs_add_test(test_sim_host sim_host/test_robot_sim.cpp sim_host/test_paper_tasks.cpp
    sim_host/test_mppi_tasks.cpp sim_host/test_scenario_table.cpp sim_host/test_campaign.cpp
    sim_host/test_early_stop.cpp sim_host/test_mppi_paper.cpp sim_host/test_mppi_default.cpp sim_host/test_faults.cpp
    sim_host/test_qemu_op_count.cpp sim_host/test_board_link.cpp)
  target_link_libraries(test_sim_host PRIVATE mppi_vs_sim)
  # The fake board of test_board_link.cpp, on PATH as qemu-system-arm.
  add_executable(mppi_vs_fake_board sim_host/fake_board.cpp)
  target_link_libraries(mppi_vs_fake_board PRIVATE mppi_vs_platform mppi_vs_warnings Threads::Threads)
  set_target_properties(mppi_vs_fake_board PROPERTIES OUTPUT_NAME qemu-system-arm
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_board)
  add_dependencies(test_sim_host mppi_vs_fake_board)
  target_compile_definitions(test_sim_host PRIVATE
    MPPI_VS_SCENARIO_TABLE="${PROJECT_SOURCE_DIR}/tests/scenario/include/mppi_vs/scenario/task113.inc"
    MPPI_VS_CAMPAIGN_DATA="${PROJECT_SOURCE_DIR}/sim_host/data/campaign"
    MPPI_VS_FAKE_BOARD_DIR="${CMAKE_CURRENT_BINARY_DIR}/fake_board")
  add_subdirectory(cli)
endif()

# ViSP 3.5 as an oracle for model/ (tests/visp/): AUTO builds the tests when
# find_package(VISP) succeeds, ON requires it (CI: .ci/run sets
# MPPI_VS_VISP=ON in the environment, so a missing ViSP fails there), OFF skips.
if(DEFINED ENV{MPPI_VS_VISP})
  set(mppi_vs_visp_default $ENV{MPPI_VS_VISP})
else()
  set(mppi_vs_visp_default AUTO)
endif()
set(MPPI_VS_VISP ${mppi_vs_visp_default} CACHE STRING "ViSP oracle tests: AUTO, ON (required) or OFF")
if(NOT CMAKE_CROSSCOMPILING AND NOT MPPI_VS_VISP STREQUAL "OFF")
  set(visp_components visp_core visp_robot visp_visual_features visp_vs)
  if(MPPI_VS_VISP STREQUAL "ON")
    find_package(VISP REQUIRED COMPONENTS ${visp_components})
  else()
    find_package(VISP QUIET COMPONENTS ${visp_components})
  endif()
  if(VISP_FOUND)
    message(STATUS "mppi_vs: ViSP ${VISP_VERSION} oracle tests (tests/visp/)")
    mppi_vs_add_test(test_visp visp/test_visp_model.cpp)
    target_include_directories(test_visp SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
    target_link_libraries(test_visp PRIVATE mppi_vs_model ${VISP_LIBRARIES})
    if(MPPI_VS_BUILD_SIM)  # whole tasks: vpServo in our simulated world
      target_sources(test_visp PRIVATE visp/test_visp_tasks.cpp)
      target_link_libraries(test_visp PRIVATE mppi_vs_sim)
    endif()
  else()
    message(STATUS "mppi_vs: ViSP not found, no oracle tests (MPPI_VS_VISP=ON to require it)")
  endif()
endif()
