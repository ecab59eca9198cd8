// The BlazePose backend with the real networks (needs tools/pose/fetch_models), on images the
// test makes or finds in Debian packages:
//  - exact geometric checks of the ROI crop -> landmark mapping: translating or rotating the
//    image (exact pixel permutations) together with the ROI must move the landmarks by exactly
//    the same translation/rotation;
//  - a real photo (python3-matplotlib's grace_hopper.jpg, 512 x 600 portrait) against hand
//    labels read off the photo (nose, shoulders), with tolerances for a portrait in which
//    BlazePose's full-body ROI is 3x the image;
//  - tracking: the detector runs on the first frame only, until the person is lost;
//  - no person in view is a normal result (no keypoints, status kNoPerson).
#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/perception/keypoints/blazepose.hpp"
#include "core/perception/keypoints/image_file.hpp"
#include "core/perception/keypoints/landmark_net.hpp"

namespace ppsbed::core::keypoints {
namespace {

const char* kPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

cv::Mat photo() { return readImageBgr(kPhoto); }

TEST(BlazePoseImage, LandmarksFollowATranslatedImageExactly) {
  const cv::Mat img = photo();
  LandmarkNet net(landmarkModelPath(poseModelDir(), LandmarkModel::kLite));
  Roi roi;
  roi.centre_px = {256, 330};
  roi.side_px = 520;
  roi.rotation = 0.1;
  const auto a = net.run(img, roi);
  // The same photo 37 px right and 21 px down in a larger canvas whose border replicates the
  // photo's edge as the crop does, and the ROI with it: the crops are the same pixels.
  cv::Mat big;
  cv::copyMakeBorder(img, big, 21, 39, 37, 43, cv::BORDER_REPLICATE);
  Roi moved = roi;
  moved.centre_px += Eigen::Vector2d(37, 21);
  const auto b = net.run(big, moved);
  for (int k = 0; k < kNumLandmarks; ++k) {
    const Eigen::Vector2d d = b.points[k].uv_px - a.points[k].uv_px;
    EXPECT_NEAR(d.x(), 37.0, 0.5) << k;
    EXPECT_NEAR(d.y(), 21.0, 0.5) << k;
  }
}

TEST(BlazePoseImage, LandmarksFollowARotatedImageExactly) {
  const cv::Mat img = photo();
  LandmarkNet net(landmarkModelPath(poseModelDir(), LandmarkModel::kLite));
  Roi roi;
  roi.centre_px = {256, 330};
  roi.side_px = 500;
  roi.rotation = 0.0;
  const auto a = net.run(img, roi);
  // 90° clockwise: continuous (x, y) -> (H − y, x); the person's up turns by +90°.
  cv::Mat rot;
  cv::rotate(img, rot, cv::ROTATE_90_CLOCKWISE);
  Roi r2;
  r2.centre_px = {img.rows - roi.centre_px.y(), roi.centre_px.x()};
  r2.side_px = roi.side_px;
  r2.rotation = roi.rotation + std::numbers::pi / 2;
  const auto b = net.run(rot, r2);
  for (int k = 0; k < kNumLandmarks; ++k) {
    const Eigen::Vector2d& p = a.points[k].uv_px;
    EXPECT_NEAR(b.points[k].uv_px.x(), img.rows - p.y(), 0.5) << k;
    EXPECT_NEAR(b.points[k].uv_px.y(), p.x(), 0.5) << k;
    EXPECT_NEAR(b.points[k].visibility, a.points[k].visibility, 0.02) << k;
  }
}

TEST(BlazePoseImage, FindsThePersonInARealPhoto) {
  BlazePose pose({});
  KeypointsInput in;
  in.left_bgr = photo();
  const auto out = pose.estimate(in);
  ASSERT_EQ(out.status, KeypointsStatus::kOk);
  EXPECT_TRUE(out.detector_ran);
  EXPECT_GT(out.detection_score, 0.5);
  EXPECT_GT(out.pose_presence, 0.9);
  ASSERT_TRUE(out.landmarks.has_value());
  // Hand labels (pixel-index coordinates) read off the photo.
  const struct {
    Keypoint k;
    Eigen::Vector2d uv;
    double tol;
  } labels[] = {{Keypoint::kHead, {261, 238}, 30},
                {Keypoint::kLeftShoulder, {420, 395}, 45},  // her left: image right
                {Keypoint::kRightShoulder, {95, 395}, 45}};
  for (const auto& l : labels) {
    const Keypoint2D& p = out.keypoints.points[static_cast<int>(l.k)];
    EXPECT_TRUE(p.valid) << keypointName(l.k);
    EXPECT_LT((p.uv_px - l.uv).norm(), l.tol) << keypointName(l.k) << " at " << p.uv_px.transpose();
  }
  // Hips, knees and ankles are below the frame: not valid.
  for (Keypoint k :
       {Keypoint::kLeftKnee, Keypoint::kRightKnee, Keypoint::kLeftAnkle, Keypoint::kRightAnkle}) {
    EXPECT_FALSE(out.keypoints.points[static_cast<int>(k)].valid) << keypointName(k);
  }
}

TEST(BlazePoseImage, TracksUntilThePersonIsLost) {
  BlazePose pose({});
  KeypointsInput in;
  in.left_bgr = photo();
  const auto f1 = pose.estimate(in);
  ASSERT_EQ(f1.status, KeypointsStatus::kOk);
  EXPECT_TRUE(f1.detector_ran);
  EXPECT_TRUE(pose.tracking());
  const auto f2 = pose.estimate(in);
  ASSERT_EQ(f2.status, KeypointsStatus::kOk);
  EXPECT_FALSE(f2.detector_ran);
  const int head = static_cast<int>(Keypoint::kHead);
  EXPECT_LT((f2.keypoints.points[head].uv_px - f1.keypoints.points[head].uv_px).norm(), 30.0);
  // The person leaves: the tracked ROI fails, the detector runs and finds nobody.
  in.left_bgr = cv::Mat(in.left_bgr.size(), CV_8UC3, cv::Scalar(120, 130, 140));
  const auto f3 = pose.estimate(in);
  EXPECT_EQ(f3.status, KeypointsStatus::kNoPerson);
  EXPECT_TRUE(f3.detector_ran);
  EXPECT_FALSE(pose.tracking());
  // reset() forgets the ROI.
  in.left_bgr = photo();
  pose.estimate(in);
  pose.reset();
  EXPECT_TRUE(pose.estimate(in).detector_ran);
}

TEST(BlazePoseImage, NoPersonInViewIsANormalResult) {
  BlazePose pose({});
  std::vector<cv::Mat> scenes;
  scenes.emplace_back(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat noise(240, 320, CV_8UC3);
  cv::RNG rng(1234);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3.0);
  scenes.push_back(noise);
  cv::Mat shapes(240, 320, CV_8UC3, cv::Scalar(200, 180, 150));
  cv::rectangle(shapes, {40, 60}, {140, 200}, cv::Scalar(30, 60, 160), cv::FILLED);
  cv::circle(shapes, {230, 110}, 50, cv::Scalar(20, 140, 40), cv::FILLED);
  scenes.push_back(shapes);
  for (size_t i = 0; i < scenes.size(); ++i) {
    KeypointsInput in;
    in.t = 0.5;
    in.left_bgr = scenes[i];
    const auto out = pose.estimate(in);
    EXPECT_EQ(out.status, KeypointsStatus::kNoPerson) << "scene " << i;
    EXPECT_TRUE(out.detector_ran);
    EXPECT_FALSE(out.landmarks.has_value());
    EXPECT_EQ(out.keypoints.t, 0.5);
    for (const auto& p : out.keypoints.points) EXPECT_FALSE(p.valid) << "scene " << i;
  }
}

TEST(BlazePoseImage, SameImageSameBytesAndBadImagesRejected) {
  KeypointsInput in;
  in.left_bgr = photo();
  BlazePose a({}), b({});
  const auto ra = a.estimate(in), rb = b.estimate(in);
  for (int k = 0; k < kNumKeypoints; ++k) {
    EXPECT_EQ(ra.keypoints.points[k].uv_px, rb.keypoints.points[k].uv_px);
    EXPECT_EQ(ra.keypoints.points[k].confidence, rb.keypoints.points[k].confidence);
  }
  in.left_bgr = cv::Mat();
  EXPECT_THROW(a.estimate(in), std::invalid_argument);
  in.left_bgr = cv::Mat(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(a.estimate(in), std::invalid_argument);
}

TEST(BlazePoseImage, EveryLandmarkModelLoadsAndFindsThePerson) {
  for (LandmarkModel m : {LandmarkModel::kFull, LandmarkModel::kHeavy}) {
    BlazePoseParams p;
    p.model = m;
    BlazePose pose(p);
    KeypointsInput in;
    in.left_bgr = photo();
    const auto out = pose.estimate(in);
    EXPECT_EQ(out.status, KeypointsStatus::kOk) << landmarkModelName(m);
    const Keypoint2D& head = out.keypoints.points[0];
    EXPECT_LT((head.uv_px - Eigen::Vector2d(261, 238)).norm(), 30) << landmarkModelName(m);
  }
}

}  // namespace
}  // namespace ppsbed::core::keypoints
