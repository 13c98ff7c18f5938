find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer, mirroring the sources.
function(mppi_vs_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main mppi_vs_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

mppi_vs_add_test(test_model
  model/test_math.cpp model/test_pose.cpp model/test_interaction.cpp model/test_afma6.cpp model/test_pinv.cpp)
target_link_libraries(test_model PRIVATE mppi_vs_model)

mppi_vs_add_test(test_firmware firmware/test_classical.cpp firmware/test_no_alloc.cpp firmware/alloc_counter.cpp
  firmware/test_mppi.cpp)
target_link_libraries(test_firmware PRIVATE mppi_vs_platform)
target_link_libraries(test_firmware PRIVATE mppi_vs_firmware)

if(MPPI_VS_BUILD_SIM)
  mppi_vs_add_test(test_sim_host sim_host/test_robot_sim.cpp sim_host/test_paper_tasks.cpp
    sim_host/test_mppi_tasks.cpp)
  target_link_libraries(test_sim_host PRIVATE mppi_vs_sim)
  add_subdirectory(cli)
endif()
