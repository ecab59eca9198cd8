#pragma once
// BlazePose's 33 body landmarks and their mapping to the paper's 13 keypoints.
//
// Landmark positions are in pixels of the input image, OpenCV pixel-index convention (the
// centre of the top-left pixel is (0, 0); u right, v down). Left/right are the person's own.
#include <Eigen/Core>
#include <array>

#include "core/msg/body.hpp"

namespace ppsbed::core::keypoints {

inline constexpr int kNumLandmarks = 33;    // body landmarks of BlazePose
inline constexpr int kNumModelPoints = 39;  // + 6 auxiliary points (33: ROI centre, 34: ROI scale)

// One landmark as estimated by the landmark network.
struct Landmark {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // image pixels
  double z = 0.0;           // depth relative to the hips, in ROI-crop pixels scaled to the image
  double visibility = 0.0;  // sigmoid of the network's visibility logit, [0, 1]
  double presence = 0.0;    // sigmoid of the network's presence logit, [0, 1]
};
using Landmarks = std::array<Landmark, kNumLandmarks>;

// BlazePose index of each of the paper's keypoints (core::Keypoint order): nose as head,
// shoulders 11/12, elbows 13/14, wrists 15/16 as hands, hips 23/24, knees 25/26, ankles 27/28.
inline constexpr std::array<int, kNumKeypoints> kBlazePoseIndexOfKeypoint = {
    0, 11, 12, 13, 14, 15, 16, 23, 24, 25, 26, 27, 28};

// Pairs of landmarks joined in overlays (BlazePose's skeleton, body part only).
inline constexpr std::array<std::array<int, 2>, 24> kSkeletonEdges = {{
    {11, 12}, {11, 13}, {13, 15}, {12, 14}, {14, 16}, {11, 23}, {12, 24}, {23, 24},
    {23, 25}, {25, 27}, {24, 26}, {26, 28}, {27, 29}, {29, 31}, {27, 31}, {28, 30},
    {30, 32}, {28, 32}, {0, 1},   {1, 2},   {2, 3},   {0, 4},   {4, 5},   {5, 6},
}};

}  // namespace ppsbed::core::keypoints
