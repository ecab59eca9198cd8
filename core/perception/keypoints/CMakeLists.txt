# 2D human keypoints in the left image: BlazePose through OpenCV DNN, and the oracle2d backend.
ppsbed_add_module(keypoints
  SOURCES model_files.cpp roi.cpp pose_detector.cpp landmark_net.cpp blazepose.cpp oracle2d.cpp overlay.cpp keypoints_config.cpp image_file.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::opencv ppsbed::eigen
  TESTS roi_test.cpp pose_detector_test.cpp landmark_net_test.cpp oracle2d_test.cpp delay_line_test.cpp
        keypoints_config_test.cpp keypoints_badinput_test.cpp
  BENCHMARKS keypoints_bench.cpp)

# Tests that need the converted models (tools/pose/fetch_models) are a second binary labelled
# "integration", so the sanitizer job (label "unit") does not run them.
if(NOT PPSBED_UNIT_ONLY)
  set(kp_tests ${PROJECT_SOURCE_DIR}/tests/core/perception/keypoints)
  add_executable(keypoints_integration_tests ${kp_tests}/onnx_conversion_test.cpp
    ${kp_tests}/blazepose_test.cpp)
  target_link_libraries(keypoints_integration_tests PRIVATE ppsbed_keypoints nlohmann_json::nlohmann_json
    ppsbed_test_main)
  gtest_discover_tests(keypoints_integration_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)

  # The command line: a real photo gives JSON with a person and writes the overlay; an
  # unreadable image and an unknown model are bad input (exit status 2, message naming it).
  set(kp_photo /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg)
  add_test(NAME keypoints_cli_photo
    COMMAND sh -c "\"$0\" keypoints \"$1\" --out \"$2\" && test -s \"$2\""
            $<TARGET_FILE:ppsbed> ${kp_photo} ${CMAKE_CURRENT_BINARY_DIR}/grace_hopper_keypoints.png)
  set_tests_properties(keypoints_cli_photo PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "\"person\": true")
  add_test(NAME keypoints_cli_badinput_unreadable_image
    COMMAND sh -c "\"$0\" keypoints /nonexistent/frame.png; test $? -eq 2" $<TARGET_FILE:ppsbed>)
  add_test(NAME keypoints_cli_badinput_not_an_image
    COMMAND sh -c "\"$0\" keypoints \"$1\"; test $? -eq 2" $<TARGET_FILE:ppsbed>
            ${PROJECT_SOURCE_DIR}/models/pose/SHA256SUMS)
  add_test(NAME keypoints_cli_badinput_unknown_model
    COMMAND sh -c "\"$0\" keypoints \"$1\" --model medium; test $? -ne 0" $<TARGET_FILE:ppsbed>
            ${kp_photo})
  set_tests_properties(keypoints_cli_badinput_unreadable_image keypoints_cli_badinput_not_an_image
    keypoints_cli_badinput_unknown_model PROPERTIES LABELS integration)
endif()

# The accuracy test on rendered frames needs sim/render and sim/human's mannequin, which are
# declared after core/: decide at the end of the configure step, once every target exists.
function(ppsbed_keypoints_render_test)
  if(PPSBED_UNIT_ONLY OR NOT TARGET ppsbed_render OR NOT TARGET ppsbed_human)
    return()
  endif()
  get_target_property(human_sources ppsbed_human SOURCES)
  if(NOT "mannequin.cpp" IN_LIST human_sources OR NOT "makehuman.cpp" IN_LIST human_sources)
    return()
  endif()
  add_executable(keypoints_render_tests
    ${PROJECT_SOURCE_DIR}/tests/core/perception/keypoints/blazepose_render_test.cpp)
  target_link_libraries(keypoints_render_tests PRIVATE ppsbed_keypoints ppsbed_render ppsbed_human
    ppsbed_test_main)
  gtest_discover_tests(keypoints_render_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
  # Not a test: measures BlazePose's hip/shoulder offsets on a calibration set of renders
  # disjoint from the test's (see site_calibration.cpp and sim/human placeKeypointSites).
  add_executable(keypoints_site_calibration
    ${PROJECT_SOURCE_DIR}/tests/core/perception/keypoints/site_calibration.cpp)
  target_link_libraries(keypoints_site_calibration PRIVATE ppsbed_keypoints ppsbed_render
    ppsbed_human)
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL ppsbed_keypoints_render_test)
