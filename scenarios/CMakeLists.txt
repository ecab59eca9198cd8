# Git revision for summary.json (at configure time).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short HEAD
                OUTPUT_VARIABLE PPSBED_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PPSBED_GIT_REVISION)
  set(PPSBED_GIT_REVISION unknown)
endif()
ppsbed_add_module(scenarios
  SOURCES scenario.cpp skin_taxels.cpp anatomical_truth.cpp perception_profile.cpp runner.cpp robot_frames.cpp run_setup.cpp run_stages.cpp run_summary.cpp oracle_perception.cpp video_frame.cpp frame_perception.cpp perception_log.cpp serial_worker.cpp bookkeeping.cpp run_log.cpp episodes.cpp atomic_file.cpp safety.cpp power_force.cpp stop_request.cpp run_status.cpp
  DEPS ppsbed::control ppsbed::robot ppsbed::pps ppsbed::keypoints ppsbed::stereo ppsbed::human ppsbed::clearance
       ppsbed::render ppsbed::world fmt::fmt nlohmann_json::nlohmann_json
  TESTS scenario_badinput_test.cpp safety_test.cpp power_force_test.cpp video_frame_test.cpp run_log_test.cpp robot_frames_test.cpp runner_test.cpp acceptance_test.cpp run_stages_test.cpp oracle_perception_test.cpp
        stop_request_test.cpp run_status_test.cpp anatomical_truth_test.cpp perception_profile_test.cpp
        robot_profile_acceptance_test.cpp skin_taxels_test.cpp skin_taxels_badinput_test.cpp scenario_test.cpp
  LABELS integration)
target_compile_definitions(ppsbed_scenarios PRIVATE PPSBED_GIT_REVISION="${PPSBED_GIT_REVISION}")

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
