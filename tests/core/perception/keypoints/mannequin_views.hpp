#pragma once
// Rendered views of the default mannequin (MakeHuman mesh, neutral pose) seen from the iCub's
// left eye at q = 0 (the robot itself is not drawn), for the BlazePose accuracy test and the
// keypoint-site calibration (keypoints_site_calibration). Needs EGL (llvmpipe is enough).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/kinematics/robot_model.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/render/ground_truth.hpp"
#include "sim/render/stereo_renderer.hpp"

namespace ppsbed::test {

// OpenCV camera at p_W looking at target_W, image-down ≈ −z_W.
inline Eigen::Isometry3d lookAt(const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d z = (target_W - p_W).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, z.cross(x), z;
  X.translation() = p_W;
  return X;
}

struct MannequinView {
  double distance;   // m, eyes to the person's frontal plane (horizontal)
  double lateral;    // m, person's offset to the side
  double look_z;     // m, height the eyes look at
  double yaw = 0.0;  // rad, the person turned about the vertical (0: facing the robot)
};

class MannequinViewRenderer {
 public:
  MannequinViewRenderer()
      : body_(sim::human::Mannequin::load({})),
        renderer_(params_, sim::render::EnvironmentParams{}, nullptr) {
    const auto robot = core::kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                                      "/models/icub/icub_upper_body.urdf");
    std::vector<Eigen::Isometry3d> X_RL;
    core::kinematics::linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
    p_W_eye_ = X_WR_ * X_RL[robot.linkIndex("l_eye_camera")].translation();
  }

  // Poses the mannequin for `v` and renders the stereo pair; X_WCl() is the left camera.
  const sim::render::StereoRender& render(const MannequinView& v) {
    sim::human::HumanPose hp;
    hp.X_WH = Eigen::Translation3d(p_W_eye_.x() - v.distance, p_W_eye_.y() + v.lateral, 0.0) *
              Eigen::AngleAxisd(v.yaw, Eigen::Vector3d::UnitZ());
    body_.setPose(hp);
    const Eigen::Vector3d target(p_W_eye_.x() - v.distance, p_W_eye_.y() + v.lateral, v.look_z);
    X_WCl_ = lookAt(p_W_eye_, target);
    const auto mesh = sim::render::humanMeshView(body_.mesh());
    sim::render::SceneState scene;
    scene.X_WR = X_WR_;
    scene.human = &mesh;
    scene.X_RCl = X_WR_.inverse() * X_WCl_;
    scene.X_RCr = scene.X_RCl * Eigen::Translation3d(0.068, 0, 0);
    renderer_.render(scene, render_);
    return render_;
  }

  const sim::human::Mannequin& body() const { return body_; }
  const Eigen::Isometry3d& X_WCl() const { return X_WCl_; }
  const core::CameraIntrinsics& intrinsics() const { return params_.intrinsics; }

 private:
  const Eigen::Isometry3d X_WR_{Eigen::Translation3d(0, 0, 0.60)};
  sim::render::RenderParams params_;
  sim::human::Mannequin body_;
  sim::render::StereoRenderer renderer_;
  Eigen::Vector3d p_W_eye_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WCl_ = Eigen::Isometry3d::Identity();
  sim::render::StereoRender render_;
};

}  // namespace ppsbed::test
