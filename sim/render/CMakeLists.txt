# sim/render: off-screen stereo rendering of the iCub's eyes through EGL (see README.md).
# The tests that need an EGL context are "integration" (left out of PPSBED_UNIT_ONLY builds).
set(render_egl_tests stereo_renderer_test.cpp robot_render_test.cpp render_badinput_test.cpp)
if(PPSBED_UNIT_ONLY)
  set(render_egl_tests)
endif()
ppsbed_add_module(render
  SOURCES egl_context.cpp camera.cpp labels.cpp mesh.cpp texture.cpp environment.cpp
          stereo_renderer.cpp ground_truth.cpp image_io.cpp head_kinematics.cpp
  DEPS ppsbed::msg ppsbed::kinematics ppsbed::eigen ppsbed::opencv ppsbed::gl ppsbed::assimp
  TESTS ${render_egl_tests}
  BENCHMARKS render_bench.cpp
  LABELS integration)

# The tests that need no EGL context (camera maths, labels, ground truth, textures, head
# kinematics) run in their own binary with label "unit", so the sanitizer job covers them.
add_executable(render_unit_tests
  ${PROJECT_SOURCE_DIR}/tests/sim/render/camera_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/render/labels_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/render/ground_truth_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/render/environment_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/render/head_kinematics_test.cpp)
target_link_libraries(render_unit_tests PRIVATE ppsbed_render GTest::gtest GTest::gtest_main)
gtest_discover_tests(render_unit_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS unit)
