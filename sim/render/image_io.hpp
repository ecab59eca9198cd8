#pragma once
// Images of a render for people and for other programs.
//
// writeRender(dir) writes, each through a temporary name and a rename:
//   left.png, right.png          BGR colour
//   depth_left.png               depth visualised (turbo colour map, near = red, 0 → black)
//   depth_left.tiff              raw metric depth, 32-bit float, m along +z (0 = nothing)
//   depth_left_mm.png            the same as 16-bit millimetres (0 = nothing, saturates at 65.5 m)
//   labels_left.png              label codes visualised (one fixed colour per code)
//   labels_left_raw.png          raw 16-bit label codes (labels.hpp)
//   depth_right.tiff             raw right depth, when the render has it
//   overview.png                 left | right over depth | labels, for a quick look
#include <filesystem>
#include <opencv2/core.hpp>

#include "sim/render/stereo_renderer.hpp"

namespace ppsbed::sim::render {

// BGR image of metric depth: turbo colour map over [near_m, far_m], black where depth = 0.
cv::Mat visualiseDepth(const cv::Mat& depth_m, double near_m = 0.2, double far_m = 4.0);
// BGR image of label codes; each code gets a fixed colour, 0 is black.
cv::Mat visualiseLabels(const cv::Mat& labels);

// Writes the files listed above into `dir` (created if missing). Throws std::runtime_error
// naming the file if a write fails.
void writeRender(const StereoRender& render, const std::filesystem::path& dir);

}  // namespace ppsbed::sim::render
