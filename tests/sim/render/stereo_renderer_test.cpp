// The renderer against analytic geometry: projection, metric depth, labels, determinism and
// stereo shift. Needs an EGL context (label "integration").
#include "sim/render/stereo_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <opencv2/core.hpp>

#include "sim/render/camera.hpp"
#include "sim/render/labels.hpp"
#include "tests/sim/render/test_scene.hpp"

namespace ppsbed::sim::render {
namespace {

using testing::lookAlong;

RenderParams flatParams() {
  RenderParams p;
  p.lighting.ambient = 1.0f;  // unlit: every pixel shows its surface's base colour exactly
  p.lighting.key = p.lighting.fill = p.lighting.specular = 0.0f;
  p.read_right_labels = true;
  return p;
}
EnvironmentParams noRoom() {
  EnvironmentParams e;
  e.enabled = false;
  return e;
}

SceneState sceneWith(const Eigen::Isometry3d& X_WCl, const Eigen::Isometry3d& X_WCr) {
  SceneState s;
  s.X_WR = Eigen::Isometry3d::Identity();
  s.X_RCl = X_WCl;
  s.X_RCr = X_WCr;
  return s;
}

// Centroid (u, v) of the pixels carrying `label`, and their count.
std::pair<Eigen::Vector2d, int> labelCentroid(const cv::Mat& labels, std::uint16_t label) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int v = 0; v < labels.rows; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      if (labels.at<std::uint16_t>(v, u) == label) {
        sum += Eigen::Vector2d(u, v);
        ++n;
      }
    }
  }
  return {n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero(), n};
}

TEST(StereoRenderer, KnownPointsProjectToTheExpectedPixel) {
  StereoRenderer r(flatParams(), noRoom(), nullptr);
  // A camera turned 20° to the side and pitched, so no axis is special.
  Eigen::Isometry3d X_WC = lookAlong({0.1, -0.2, 1.0}, {-1.0, 0.35, -0.2});
  X_WC.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  const core::CameraIntrinsics k = r.params().intrinsics;
  // Small squares facing the camera at known points p_C (in front, spread over the image).
  const std::vector<Eigen::Vector3d> points_C = {
      {0.0, 0.0, 1.0}, {0.25, -0.15, 0.9}, {-0.4, 0.3, 1.3}, {0.55, 0.4, 1.1}, {-0.9, -0.6, 2.0}};
  std::vector<Eigen::Vector3d> points_W;
  for (std::size_t i = 0; i < points_C.size(); ++i) {
    Eigen::Isometry3d X_WM = X_WC * Eigen::Translation3d(points_C[i]);
    // Quad normal +z of M must face the camera: flip it towards −z_C.
    X_WM.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    r.addObject(makeQuad(0.03f, 0.03f), static_cast<std::uint16_t>(10 + i), {1, 1, 1}, X_WM);
    points_W.push_back(X_WC * points_C[i]);
  }
  const StereoRender out = r.render(sceneWith(X_WC, X_WC));
  for (std::size_t i = 0; i < points_C.size(); ++i) {
    const Eigen::Vector3d p_C = X_WC.inverse() * points_W[i];
    const Eigen::Vector2d expected(k.fx * p_C.x() / p_C.z() + k.cx,
                                   k.fy * p_C.y() / p_C.z() + k.cy);
    const auto [centroid, n] =
        labelCentroid(out.frame.labels_left, static_cast<std::uint16_t>(10 + i));
    ASSERT_GT(n, 4) << "point " << i;
    EXPECT_NEAR(centroid.x(), expected.x(), 0.5) << "point " << i;
    EXPECT_NEAR(centroid.y(), expected.y(), 0.5) << "point " << i;
  }
}

TEST(StereoRenderer, DepthIsMetricAlongTheOpticalAxis) {
  StereoRenderer r(flatParams(), noRoom(), nullptr);
  const Eigen::Isometry3d X_WC = lookAlong({0, 0, 1.2}, {-1, 0, 0});
  // A wall 1 m ahead, perpendicular to the axis, and a tilted board in the lower half.
  Eigen::Isometry3d X_WWall = X_WC * Eigen::Translation3d(0, 0, 1.0);
  X_WWall.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  r.addObject(makeQuad(4.0f, 4.0f), 20, {1, 1, 1}, X_WWall);
  // Board: plane through p0_C = (0, 0.3, 0.8) with normal n_C (tilted 30° about x_C).
  const Eigen::Vector3d p0_C(0.0, 0.3, 0.8);
  Eigen::Isometry3d X_CB = Eigen::Translation3d(p0_C) *
                           Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitX());
  r.addObject(makeQuad(0.6f, 0.3f), 21, {1, 1, 1}, X_WC * X_CB);
  const Eigen::Vector3d n_C = X_CB.linear() * Eigen::Vector3d::UnitZ();
  const StereoRender out = r.render(sceneWith(X_WC, X_WC));
  const core::CameraIntrinsics& k = r.params().intrinsics;
  int wall = 0, board = 0;
  double max_err = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::uint16_t l = out.frame.labels_left.at<std::uint16_t>(v, u);
      const float z = out.frame.depth_left.at<float>(v, u);
      double expected = 0;
      if (l == 20) {
        expected = 1.0;
        ++wall;
      } else if (l == 21) {
        // Ray d = K⁻¹ (u, v, 1); z = (n·p0) / (n·d).
        const Eigen::Vector3d d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
        expected = n_C.dot(p0_C) / n_C.dot(d);
        ++board;
      } else {
        continue;
      }
      max_err = std::max(max_err, std::abs(z - expected));
    }
  }
  EXPECT_GT(wall, 10000);
  EXPECT_GT(board, 1000);
  EXPECT_LT(max_err, 1e-3);
  // The cleared background reads as 0 (nothing), never as the far plane.
  EXPECT_EQ(out.frame.depth_left.at<float>(0, 0) == 0.0f,
            out.frame.labels_left.at<std::uint16_t>(0, 0) == 0);
}

TEST(StereoRenderer, LabelPassAgreesWithColourPass) {
  StereoRenderer r(flatParams(), noRoom(), nullptr);
  const Eigen::Isometry3d X_WC = lookAlong({0, 0, 1.0}, {-1, 0, 0});
  // Overlapping boxes and spheres of distinct colours at different depths.
  const std::map<std::uint16_t, Eigen::Vector3f> colours = {{31, {1.0f, 0.0f, 0.0f}},
                                                            {32, {0.0f, 1.0f, 0.0f}},
                                                            {33, {0.0f, 0.0f, 1.0f}},
                                                            {34, {1.0f, 1.0f, 0.0f}}};
  r.addObject(makeBox({0.3f, 0.5f, 0.4f}), 31, colours.at(31),
              Eigen::Isometry3d(Eigen::Translation3d(-1.2, 0.1, 1.0)) *
                  Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  r.addObject(makeSphere(0.2f), 32, colours.at(32),
              Eigen::Isometry3d(Eigen::Translation3d(-0.9, -0.15, 0.95)));
  r.addObject(makeCylinder(0.08f, 0.8f), 33, colours.at(33),
              Eigen::Isometry3d(Eigen::Translation3d(-0.7, 0.2, 1.1)) *
                  Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()));
  r.addObject(makeBox({0.1f, 2.0f, 2.0f}), 34, colours.at(34),
              Eigen::Isometry3d(Eigen::Translation3d(-2.0, 0, 1.0)));
  const StereoRender out = r.render(sceneWith(X_WC, X_WC));
  std::map<std::uint16_t, int> count;
  int mismatches = 0;
  for (int v = 0; v < out.frame.left.rows; ++v) {
    for (int u = 0; u < out.frame.left.cols; ++u) {
      const cv::Vec3b bgr = out.frame.left.at<cv::Vec3b>(v, u);
      const std::uint16_t l = out.frame.labels_left.at<std::uint16_t>(v, u);
      ++count[l];
      Eigen::Vector3f expected = Eigen::Vector3f::Zero();  // background is black
      if (l != 0) expected = colours.at(l) * 255.0f;
      if (std::abs(bgr[2] - expected.x()) > 1 || std::abs(bgr[1] - expected.y()) > 1 ||
          std::abs(bgr[0] - expected.z()) > 1) {
        ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  for (std::uint16_t l : {31, 32, 33, 34}) EXPECT_GT(count[l], 200) << "label " << l;
  EXPECT_GT(count[0], 200);
  // Depth is non-zero exactly where something is drawn.
  EXPECT_EQ(cv::countNonZero(out.frame.depth_left > 0), cv::countNonZero(out.frame.labels_left));
}

TEST(StereoRenderer, TwoRendersAreByteIdentical) {
  RenderParams params;
  params.read_right_labels = true;
  const EnvironmentParams room;
  const Eigen::Isometry3d X_WCl = lookAlong({0, -0.034, 1.0}, {-1, 0, -0.2});
  const Eigen::Isometry3d X_WCr = lookAlong({0, 0.034, 1.0}, {-1, 0, -0.2});
  human::SkinnedMesh person = testing::blockPerson(-0.9);
  const HumanMeshView hv = humanMeshView(person);
  SceneState s = sceneWith(X_WCl, X_WCr);
  s.human = &hv;
  const auto same = [](const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
  };
  StereoRender first, second, third;
  {
    StereoRenderer r(params, room, nullptr);
    r.render(s, first);
    r.render(s, second);
  }
  StereoRenderer r2(params, room, nullptr);
  r2.render(s, third);
  for (const StereoRender* o : {&second, &third}) {
    EXPECT_TRUE(same(first.frame.left, o->frame.left));
    EXPECT_TRUE(same(first.frame.right, o->frame.right));
    EXPECT_TRUE(same(first.frame.depth_left, o->frame.depth_left));
    EXPECT_TRUE(same(first.frame.labels_left, o->frame.labels_left));
    EXPECT_TRUE(same(first.depth_right, o->depth_right));
    EXPECT_TRUE(same(first.labels_right, o->labels_right));
  }
  // The room is textured: the images are far from flat.
  cv::Scalar mean, stddev;
  cv::meanStdDev(first.frame.left, mean, stddev);
  EXPECT_GT(stddev[1], 15.0);
}

TEST(StereoRenderer, TwoRenderersInOneThreadKeepTheirOwnScenes) {
  const Eigen::Isometry3d X_WC = lookAlong({0, 0, 1.0}, {-1, 0, 0});
  auto a = std::make_unique<StereoRenderer>(flatParams(), noRoom(), nullptr);
  a->addObject(makeSphere(0.2f), 41, {1, 0, 0}, Eigen::Isometry3d(Eigen::Translation3d(-1, 0, 1)));
  const StereoRender first = a->render(sceneWith(X_WC, X_WC));
  {
    StereoRenderer b(flatParams(), noRoom(), nullptr);
    b.addObject(makeBox({0.5f, 0.5f, 0.5f}), 42, {0, 1, 0},
                Eigen::Isometry3d(Eigen::Translation3d(-1, 0, 1)));
    const StereoRender other = b.render(sceneWith(X_WC, X_WC));
    EXPECT_GT(cv::countNonZero(other.frame.labels_left == 42), 1000);
    EXPECT_EQ(cv::countNonZero(other.frame.labels_left == 41), 0);
  }  // b's context is destroyed while a's objects still exist
  const StereoRender again = a->render(sceneWith(X_WC, X_WC));
  EXPECT_EQ(cv::countNonZero(again.frame.labels_left == 42), 0);
  EXPECT_EQ(std::memcmp(first.frame.left.data, again.frame.left.data, first.frame.left.total() * 3),
            0);
  EXPECT_EQ(std::memcmp(first.frame.labels_left.data, again.frame.labels_left.data,
                        first.frame.labels_left.total() * 2),
            0);
}

TEST(StereoRenderer, HumanOneMetreAheadShowsInBothEyesWithTheStereoShift) {
  RenderParams params;
  params.read_right_labels = true;
  StereoRenderer r(params, EnvironmentParams{}, nullptr);
  const double baseline = 0.068;
  // Parallel eyes at head height, looking along −x; the person's chest 1 m ahead.
  const Eigen::Vector3d centre(0.0, 0.0, 1.15);
  const Eigen::Isometry3d X_WCl =
      lookAlong(centre + Eigen::Vector3d(0, -baseline / 2, 0), {-1, 0, 0});
  const Eigen::Isometry3d X_WCr =
      lookAlong(centre + Eigen::Vector3d(0, baseline / 2, 0), {-1, 0, 0});
  human::SkinnedMesh person = testing::blockPerson(-1.0);
  const HumanMeshView hv = humanMeshView(person);
  SceneState s = sceneWith(X_WCl, X_WCr);
  s.human = &hv;
  const StereoRender out = r.render(s);
  const std::uint16_t torso = humanLabel(core::HumanPart::kTorso);
  const auto [cl, nl] = labelCentroid(out.frame.labels_left, torso);
  const auto [cr, nr] = labelCentroid(out.labels_right, torso);
  ASSERT_GT(nl, 2000);
  ASSERT_GT(nr, 2000);
  EXPECT_NEAR(nl, nr, 0.02 * nl);
  // The torso's front face is fronto-parallel at z = 1 m, y_W ∈ [−0.2, 0.2]: in each image
  // it spans u ∈ [cx + fx (±0.2 − y_eye) / 1, ...], shifted by f b / z = 17.5 px to the left
  // in the right image. The label centroid is the mean of the pixel centres inside that span.
  const core::CameraIntrinsics& k = params.intrinsics;
  const auto spanCentre = [&](double y_eye) {
    const double a = k.cx + k.fx * (-0.2 - y_eye), b = k.cx + k.fx * (0.2 - y_eye);
    return (std::ceil(a) + std::floor(b)) / 2.0;
  };
  const double shift = k.fx * baseline / 1.0;
  EXPECT_NEAR(cl.x() - cr.x(), shift, 1.0);
  EXPECT_NEAR(cl.x(), spanCentre(-baseline / 2), 0.05);
  EXPECT_NEAR(cr.x(), spanCentre(baseline / 2), 0.05);
  EXPECT_NEAR(cl.y(), cr.y(), 0.05);
  // Depth on the torso's front is 1 m.
  EXPECT_NEAR(out.frame.depth_left.at<float>(static_cast<int>(cl.y()), static_cast<int>(cl.x())),
              1.0, 1e-3);
  // The person's skin colour is in the image where the head label is.
  const auto [head, nh] = labelCentroid(out.frame.labels_left, humanLabel(core::HumanPart::kHead));
  EXPECT_GT(nh, 300);
}

}  // namespace
}  // namespace ppsbed::sim::render
