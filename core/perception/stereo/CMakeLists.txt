ppsbed_add_module(stereo
  SOURCES rectify.cpp disparity.cpp sgbm_matcher.cpp true_disparity.cpp limb_constraints.cpp
          skeleton3d.cpp self_model.cpp plausibility.cpp skeleton_distance.cpp perception_error.cpp stereo_pipeline.cpp stereo_config.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::kinematics ppsbed::opencv ppsbed::eigen
  TESTS synthetic_scene.cpp rectify_test.cpp disparity_test.cpp skeleton3d_test.cpp
        limb_constraints_test.cpp self_model_test.cpp plausibility_test.cpp plausibility_badinput_test.cpp perception_error_test.cpp skeleton_distance_test.cpp stereo_pipeline_test.cpp
        stereo_config_test.cpp stereo_badinput_test.cpp
  TEST_DEPS ppsbed::kinematics
  BENCHMARKS stereo_bench.cpp ../core/perception/stereo/synthetic_scene.cpp)

# End-to-end on frames from sim/render (needs EGL): its own binary, label "integration".
# The targets it links are declared later (sim/ is configured after core/): CMake resolves
# them at generation time.
if(NOT PPSBED_UNIT_ONLY)
  add_executable(stereo_integration_tests
    ${PROJECT_SOURCE_DIR}/tests/core/perception/stereo/stereo_render_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/core/perception/stereo/stereo_mannequin_test.cpp)
  target_link_libraries(stereo_integration_tests PRIVATE ppsbed_stereo ppsbed_render
    ppsbed_human ppsbed_kinematics ppsbed_test_main)
  gtest_discover_tests(stereo_integration_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS integration)
endif()
