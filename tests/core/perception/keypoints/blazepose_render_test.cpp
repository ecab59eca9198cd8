// BlazePose on rendered frames of the default mannequin (MakeHuman mesh), the accuracy
// criterion: at 320 × 240, a person 0.8–1.5 m from the eyes facing the robot, every keypoint
// visible in the image (true projection in the image and not hidden, from the rendered depth)
// is found, within 8 px of its true projection. Both the detection frame and the following
// tracked frame are checked. Prints the per-keypoint median error over all views.
// Needs EGL (llvmpipe is enough), the converted models and sim/human + sim/render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/kinematics/robot_model.hpp"
#include "core/perception/keypoints/blazepose.hpp"
#include "core/perception/keypoints/overlay.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/render/ground_truth.hpp"
#include "sim/render/stereo_renderer.hpp"

namespace ppsbed::core::keypoints {
namespace {

constexpr double kMaxErrorPx = 8.0;

// OpenCV camera at p_W looking at target_W, image-down ≈ −z_W.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d z = (target_W - p_W).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, z.cross(x), z;
  X.translation() = p_W;
  return X;
}

struct View {
  double distance;  // m, eyes to the person's frontal plane (horizontal)
  double lateral;   // m, person's offset to the side
  double look_z;    // m, height the eyes look at
};

TEST(BlazePoseRender, KeypointsWithin8PxOfTheTruth) {
  // Eye height from the robot model at q = 0 (the robot itself is not drawn).
  const auto robot = kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                              "/models/icub/icub_upper_body.urdf");
  std::vector<Eigen::Isometry3d> X_RL;
  linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
  const Eigen::Isometry3d X_WR(Eigen::Translation3d(0, 0, 0.60));
  const Eigen::Vector3d p_W_eye = X_WR * X_RL[robot.linkIndex("l_eye_camera")].translation();

  sim::human::Mannequin body = sim::human::Mannequin::load({});  // MakeHuman, the default
  sim::render::RenderParams rp;
  sim::render::StereoRenderer renderer(rp, sim::render::EnvironmentParams{}, nullptr);
  BlazePose pose({});

  // The eyes look at the upper body, as the iCub does when a person comes close.
  const std::vector<View> views = {
      {0.8, 0.0, 1.35}, {1.0, 0.1, 1.3}, {1.2, -0.1, 1.25}, {1.5, 0.0, 1.2}};
  std::map<int, std::vector<double>> errors;
  int checked = 0;
  for (const View& v : views) {
    sim::human::HumanPose hp;
    hp.X_WH = Eigen::Translation3d(p_W_eye.x() - v.distance, p_W_eye.y() + v.lateral, 0.0);
    body.setPose(hp);
    const Eigen::Vector3d target(p_W_eye.x() - v.distance, p_W_eye.y() + v.lateral, v.look_z);
    const Eigen::Isometry3d X_WCl = lookAt(p_W_eye, target);
    const auto mesh = sim::render::humanMeshView(body.mesh());
    sim::render::SceneState scene;
    scene.X_WR = X_WR;
    scene.human = &mesh;
    scene.X_RCl = X_WR.inverse() * X_WCl;
    scene.X_RCr = scene.X_RCl * Eigen::Translation3d(0.068, 0, 0);
    const sim::render::StereoRender r = renderer.render(scene);
    const auto& kp_W = body.keypoints_W();
    const auto truth =
        sim::render::projectPoints(std::span<const Eigen::Vector3d>(kp_W.data(), kp_W.size()),
                                   X_WCl, rp.intrinsics, r.frame.depth_left);
    pose.reset();
    KeypointsInput in;
    in.left_bgr = r.frame.left;
    for (int frame = 0; frame < 2; ++frame) {  // 0: with detection, 1: tracked
      const KeypointsOutput out = pose.estimate(in);
      const std::string tag = "d=" + std::to_string(v.distance) + " frame " + std::to_string(frame);
      EXPECT_EQ(out.detector_ran, frame == 0) << tag;
      if (const char* dir = std::getenv("PPSBED_KEYPOINTS_DEBUG_DIR")) {
        char name[256];
        std::snprintf(name, sizeof name, "%s/render_%.1f_%d.png", dir, v.distance, frame);
        cv::imwrite(name, drawKeypoints(r.frame.left, out));
      }
      ASSERT_EQ(out.status, KeypointsStatus::kOk) << tag << ": no person found";
      for (int k = 0; k < kNumKeypoints; ++k) {
        if (!truth[k].visible) continue;
        const Keypoint2D& p = out.keypoints.points[k];
        EXPECT_TRUE(p.valid) << tag << ": " << kKeypointNames[k] << " visible but not found";
        const double e = (p.uv_px - truth[k].uv_px).norm();
        EXPECT_LE(e, kMaxErrorPx) << tag << ": " << kKeypointNames[k] << " at "
                                  << p.uv_px.transpose() << ", truth "
                                  << truth[k].uv_px.transpose();
        errors[k].push_back(e);
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 40);  // the views do show most of the upper body
  std::printf("per-keypoint median error (px) over %zu views x 2 frames:\n", views.size());
  for (auto& [k, e] : errors) {
    std::sort(e.begin(), e.end());
    std::printf("  %-10s n=%2zu median %.2f max %.2f\n", std::string(kKeypointNames[k]).c_str(),
                e.size(), e[e.size() / 2], e.back());
  }
}

}  // namespace
}  // namespace ppsbed::core::keypoints
