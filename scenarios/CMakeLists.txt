ppsbed_add_module(scenarios
  SOURCES scenario.cpp skin_taxels.cpp anatomical_truth.cpp perception_profile.cpp runner.cpp robot_frames.cpp run_setup.cpp run_stages.cpp run_summary.cpp oracle_perception.cpp video_frame.cpp frame_perception.cpp perception_log.cpp serial_worker.cpp bookkeeping.cpp run_log.cpp episodes.cpp atomic_file.cpp safety.cpp power_force.cpp stop_request.cpp run_status.cpp
  DEPS ppsbed::control ppsbed::robot ppsbed::pps ppsbed::keypoints ppsbed::stereo ppsbed::human ppsbed::clearance
       ppsbed::render ppsbed::world fmt::fmt nlohmann_json::nlohmann_json
  TESTS scenario_badinput_test.cpp safety_test.cpp power_force_test.cpp video_frame_test.cpp run_log_test.cpp robot_frames_test.cpp runner_test.cpp acceptance_test.cpp run_stages_test.cpp oracle_perception_test.cpp
        stop_request_test.cpp run_status_test.cpp anatomical_truth_test.cpp perception_profile_test.cpp
        robot_profile_acceptance_test.cpp skin_taxels_test.cpp skin_taxels_badinput_test.cpp scenario_test.cpp
  LABELS integration)
# The git revision for summary.json, found at every build (git_revision.cmake).
add_custom_target(ppsbed_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.hpp
  COMMENT "git revision for summary.json")
add_dependencies(ppsbed_scenarios ppsbed_git_revision)
target_include_directories(ppsbed_scenarios PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The parts of the runner that need no renderer, network or whole run (atomic files, the
# worker thread, a frame's perception on analytic stereo scenes, the bookkeeping): their own
# binary with label "unit", so the sanitizer job covers them.
add_executable(scenarios_unit_tests
  ${PROJECT_SOURCE_DIR}/tests/scenarios/atomic_file_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenarios/serial_worker_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenarios/frame_perception_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenarios/bookkeeping_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenarios/episodes_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenarios/perception_log_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/perception/stereo/synthetic_scene.cpp)
target_link_libraries(scenarios_unit_tests PRIVATE ppsbed_scenarios ppsbed_test_main)
gtest_discover_tests(scenarios_unit_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS unit)

# The regression in CI size: re-run the committed oracle baselines (results/baselines/*.json,
# two runs each) and fail on a clearance drop or non-deterministic output. The full-perception
# baselines (results/baselines/blazepose/) are re-run by hand: `ppsbed regress --baselines
# results/baselines/blazepose`.
if(NOT PPSBED_UNIT_ONLY)
  add_test(NAME regress_committed_baselines
           COMMAND ppsbed regress --baselines ${PROJECT_SOURCE_DIR}/results/baselines
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(regress_committed_baselines PROPERTIES LABELS integration TIMEOUT 600)
endif()

# The perception benchmark by range (ppsbed bench perception).
add_subdirectory(perception_bench)
