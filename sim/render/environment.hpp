#pragma once
// The room around the robot and the human, in the world frame W (z up, floor z_W = 0;
// robot root at (0, 0, 0.60); the human stands at negative x facing +x).
//
//   floor   z = 0, from x_back_wall to x_front_wall, y ± half_width
//   walls   behind the human (x = x_back_wall), to both sides (y = ± half_width), behind
//           the robot (x = x_front_wall), height `height`; ceiling at z = height
//   table   a top of size table_size at height table_height on four legs, between robot
//           and human (low enough that the eyes see the human from the hips up)
// Every surface has a procedural texture (texture.hpp) so stereo matching has features.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/render/mesh.hpp"
#include "sim/render/texture.hpp"

namespace ppsbed::sim::render {

struct EnvironmentParams {
  bool enabled = true;
  double x_back_wall = -3.0;  // m, behind the human
  double x_front_wall = 1.5;  // m, behind the robot
  double half_width = 2.5;    // m, side walls at y = ± half_width
  double height = 2.8;        // m, walls and ceiling
  bool table = true;
  Eigen::Vector2d table_centre_xy{-0.55, 0.0};  // m
  Eigen::Vector2d table_size_xy{0.40, 1.00};    // m (depth along x, width along y)
  double table_height = 0.40;                   // m, top surface
  std::uint32_t texture_seed = 1;
};

// A piece of the environment: geometry in W, its label, its texture and the size in metres
// that one texture tile covers.
struct EnvironmentPiece {
  TriangleMesh mesh;  // in W
  std::uint16_t label = 0;
  TextureKind texture = TextureKind::kWall;
  float tile_m = 1.0f;
};

// Throws std::invalid_argument naming the field for an impossible room (walls on the wrong
// side of the origin, table outside the room, non-positive sizes).
std::vector<EnvironmentPiece> makeEnvironment(const EnvironmentParams& p);

}  // namespace ppsbed::sim::render
