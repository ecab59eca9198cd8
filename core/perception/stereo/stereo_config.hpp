#pragma once
// The YAML schema of the stereo stage and its conversion to StereoParams.
//
// stereoSchema() is a Map node to be placed under a key of a scenario schema (for example
// `perception.stereo`); stereoParamsFromNode() reads the node after config::resolve().
// Keys (all optional; `ppsbed` prints the table with defaults via config::describe()):
//
//   rectify:  alpha, recompute_tol_rad, recompute_tol_m, max_relative_rotation_deg,
//             max_baseline_angle_deg
//   sgbm:     num_disparities, min_disparity, block_size, p1_per_pixel, p2_per_pixel,
//             disp12_max_diff, pre_filter_cap, uniqueness_ratio, speckle_window_size,
//             speckle_range, mode, lr_check_px, pad_left
//   skeleton: window, step, max_depth_m, min_confidence, min_valid_samples,
//             limb_constraints, hand_beyond_wrist_m, median_window, hold_time_s,
//             obstacle_radius_m, valence {keypoint name: θ}, obstacle_parts [names]
#include <string>

#include "core/config/schema.hpp"
#include "core/perception/stereo/stereo_pipeline.hpp"

namespace ppsbed::core::stereo {

config::NodePtr stereoSchema();

// `node`: the resolved stereo node; `file` and `key` (e.g. "perception.stereo") name it in
// messages. Throws config::ConfigError naming file: key for values the schema cannot check
// (unknown keypoint names, num_disparities not a multiple of 16, even window sizes, ...).
StereoParams stereoParamsFromNode(const YAML::Node& node, const std::string& file,
                                  const std::string& key);

}  // namespace ppsbed::core::stereo
