# 2D human keypoints in the left image: BlazePose through OpenCV DNN, and the oracle2d backend.
ppsbed_add_module(keypoints
  SOURCES model_files.cpp roi.cpp pose_detector.cpp landmark_net.cpp blazepose.cpp oracle2d.cpp overlay.cpp keypoints_config.cpp image_file.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::opencv ppsbed::eigen
  TESTS roi_test.cpp pose_detector_test.cpp oracle2d_test.cpp delay_line_test.cpp
        keypoints_config_test.cpp keypoints_badinput_test.cpp
  BENCHMARKS keypoints_bench.cpp)

# Tests that need the converted models (tools/pose/fetch_models) are a second binary labelled
# "integration", so the sanitizer job (label "unit") does not run them.
if(NOT PPSBED_UNIT_ONLY)
  set(kp_tests ${PROJECT_SOURCE_DIR}/tests/core/perception/keypoints)
  add_executable(keypoints_integration_tests ${kp_tests}/onnx_conversion_test.cpp)
  target_link_libraries(keypoints_integration_tests PRIVATE ppsbed_keypoints nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(keypoints_integration_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
endif()
