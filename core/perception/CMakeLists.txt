# core/perception holds two modules: keypoints/ (2D human keypoints: BlazePose, oracle2d)
# and stereo/ (rectification, disparity, skeleton3D). Each sub-folder declares itself.
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(sub ${child} DIRECTORY)
  add_subdirectory(${sub})
endforeach()
