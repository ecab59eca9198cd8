ppsbed_add_module(stereo
  SOURCES rectify.cpp disparity.cpp sgbm_matcher.cpp true_disparity.cpp limb_constraints.cpp
          skeleton3d.cpp perception_error.cpp stereo_pipeline.cpp stereo_config.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::opencv ppsbed::eigen
  TESTS synthetic_scene.cpp rectify_test.cpp disparity_test.cpp skeleton3d_test.cpp
        limb_constraints_test.cpp perception_error_test.cpp stereo_pipeline_test.cpp
        stereo_config_test.cpp stereo_badinput_test.cpp
  TEST_DEPS ppsbed::kinematics
  BENCHMARKS stereo_bench.cpp ../core/perception/stereo/synthetic_scene.cpp)
