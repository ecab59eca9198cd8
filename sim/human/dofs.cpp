#include "sim/human/dofs.hpp"

namespace ppsbed::sim::human {

const std::vector<Dof>& dofTable() {
  static const std::vector<Dof> table = [] {
    std::vector<Dof> t;
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                          Z = Eigen::Vector3d::UnitZ();
    auto trunk = [&](const std::string& n, Joint j) {
      t.push_back({n + "_flexion", j, Y, 0});
      t.push_back({n + "_lateral", j, -X, 1});
      t.push_back({n + "_twist", j, Z, 2});
    };
    trunk("pelvis", Joint::kPelvis);
    trunk("spine", Joint::kSpine);
    trunk("chest", Joint::kChest);
    trunk("neck", Joint::kNeck);
    trunk("head", Joint::kHead);
    for (int side = 0; side < 2; ++side) {
      const std::string p = side == 0 ? "l_" : "r_";
      const double sg = side == 0 ? 1.0 : -1.0;
      const bool L = side == 0;
      t.push_back(
          {p + "shoulder_flexion", L ? Joint::kLeftShoulder : Joint::kRightShoulder, -Y, 0});
      t.push_back(
          {p + "shoulder_abduction", L ? Joint::kLeftShoulder : Joint::kRightShoulder, sg * X, 1});
      t.push_back(
          {p + "shoulder_rotation", L ? Joint::kLeftShoulder : Joint::kRightShoulder, -sg * Z, 2});
      t.push_back({p + "elbow_flexion", L ? Joint::kLeftElbow : Joint::kRightElbow, -Y, 0});
      t.push_back({p + "wrist_flexion", L ? Joint::kLeftWrist : Joint::kRightWrist, -sg * X, 0});
      t.push_back({p + "hip_flexion", L ? Joint::kLeftHip : Joint::kRightHip, -Y, 0});
      t.push_back({p + "hip_abduction", L ? Joint::kLeftHip : Joint::kRightHip, sg * X, 1});
      t.push_back({p + "hip_rotation", L ? Joint::kLeftHip : Joint::kRightHip, -sg * Z, 2});
      t.push_back({p + "knee_flexion", L ? Joint::kLeftKnee : Joint::kRightKnee, Y, 0});
      t.push_back({p + "ankle_flexion", L ? Joint::kLeftAnkle : Joint::kRightAnkle, -Y, 0});
    }
    return t;
  }();
  return table;
}

int dofIndex(const std::string& name) {
  const auto& t = dofTable();
  for (int i = 0; i < static_cast<int>(t.size()); ++i)
    if (t[i].name == name) return i;
  return -1;
}

void dofsToRotations(const std::vector<double>& angles,
                     std::array<Eigen::Quaterniond, kNumJoints>& q) {
  const auto& t = dofTable();
  q.fill(Eigen::Quaterniond::Identity());
  for (int order = 0; order < 3; ++order)
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i].order == order && angles[i] != 0.0)
        q[idx(t[i].joint)] =
            q[idx(t[i].joint)] * Eigen::Quaterniond(Eigen::AngleAxisd(angles[i], t[i].axis));
}

}  // namespace ppsbed::sim::human
