#pragma once
// The true disparity of the rectified left image, from the renderer's metric depth of the
// unrectified left image (for measuring a matcher, never used by the pipeline itself).
//
// For each rectified left pixel (u', v') the ray of Cl' through it is followed back into the
// original left image; the depth there (along +z of Cl, m) fixes the point, and its depth Z'
// along +z of Cl' gives d = f'·b / Z'. Depth is interpolated bilinearly where the four
// neighbours agree within 2 % and taken from the nearest pixel across depth edges, so
// silhouettes do not get blended depths. Pixels with depth 0 (nothing) or outside the
// original image get kInvalidDisparity.
#include <opencv2/core.hpp>

#include "core/perception/stereo/rectify.hpp"

namespace ppsbed::core::stereo {

// depth_left: CV_32FC1, original left image size. Writes true_disparity (CV_32FC1, px).
void trueDisparityFromDepth(const Rectifier& rectifier, const cv::Mat& depth_left,
                            cv::Mat& true_disparity);

}  // namespace ppsbed::core::stereo
