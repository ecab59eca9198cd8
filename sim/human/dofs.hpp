#pragma once
// Anatomical joint angles of the scripted motion: each named degree of freedom turns one
// joint about one axis of its canonical frame (H-aligned in the neutral pose: x forward,
// y left, z up), signed so that the name reads naturally: `l_shoulder_flexion: 90` raises
// the left arm forward to horizontal, `l_elbow_flexion: 90` bends the elbow to a right
// angle, `spine_flexion: 20` leans forward, `neck_twist: 30` turns the head to the left.
// A joint's rotation is q = R(flexion) · R(abduction / lateral) · R(rotation / twist).
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

struct Dof {
  std::string name;
  Joint joint;
  Eigen::Vector3d axis;  // canonical frame
  int order;             // position in the joint's product (0 first)
};

// Every named DOF (a fixed table).
const std::vector<Dof>& dofTable();
// Index into dofTable() or −1.
int dofIndex(const std::string& name);
// Joint rotations of a vector of DOF angles (rad, dofTable() order).
void dofsToRotations(const std::vector<double>& angles,
                     std::array<Eigen::Quaterniond, kNumJoints>& q);

}  // namespace ppsbed::sim::human
