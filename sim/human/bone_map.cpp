#include "sim/human/bone_map.hpp"

#include <algorithm>

#include "core/config/schema.hpp"

namespace ppsbed::sim::human {

namespace cfg = core::config;

BoneMap checkBoneMap(const std::vector<std::pair<std::string, std::string>>& bone_to_joint,
                     const std::vector<std::string>& bones, const std::string& source,
                     const std::string& bones_source) {
  BoneMap map;
  std::vector<std::string> joint_names(kJointNames.begin(), kJointNames.end());
  for (const auto& [bone, joint] : bone_to_joint) {
    if (std::find(bones.begin(), bones.end(), bone) == bones.end()) {
      const auto near = cfg::closestMatch(bone, bones);
      throw cfg::ConfigError(source + ": key 'bones." + bone + "': " + bones_source +
                             " has no bone '" + bone + "'" +
                             (near ? " (did you mean '" + *near + "'?)" : std::string()));
    }
    const auto j = jointFromName(joint);
    if (!j) {
      const auto near = cfg::closestMatch(joint, joint_names);
      throw cfg::ConfigError(source + ": key 'bones." + bone + "': unknown joint '" + joint + "'" +
                             (near ? " (did you mean '" + *near + "'?)" : std::string()));
    }
    if (!map[idx(*j)].empty())
      throw cfg::ConfigError(source + ": key 'bones." + bone + "': joint '" + joint +
                             "' is already played by bone '" + map[idx(*j)] + "'");
    map[idx(*j)] = bone;
  }
  std::string missing;
  for (int j = 0; j < kNumJoints; ++j)
    if (map[j].empty()) missing += (missing.empty() ? "" : ", ") + std::string(kJointNames[j]);
  if (!missing.empty())
    throw cfg::ConfigError(source + ": key 'bones': no bone plays the joints " + missing);
  return map;
}

BoneMap readBoneMap(const std::string& path, const std::vector<std::string>& bones,
                    const std::string& bones_source) {
  static const cfg::NodePtr schema =
      cfg::Map({{"bones", cfg::OpenMap(cfg::RequiredString("skeleton joint played by this bone"),
                                       "the file's bone name → joint name")}});
  const YAML::Node doc = cfg::resolve(*schema, cfg::loadFile(path), path);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& kv : doc["bones"])
    pairs.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
  return checkBoneMap(pairs, bones, path, bones_source);
}

std::vector<std::pair<std::string, std::string>> cmuBoneMap() {
  return {{"Hips", "pelvis"},         {"LowerBack", "spine"},
          {"Spine1", "chest"},        {"Neck", "neck"},
          {"Head", "head"},           {"LeftArm", "l_shoulder"},
          {"LeftForeArm", "l_elbow"}, {"LeftHand", "l_wrist"},
          {"RightArm", "r_shoulder"}, {"RightForeArm", "r_elbow"},
          {"RightHand", "r_wrist"},   {"LeftUpLeg", "l_hip"},
          {"LeftLeg", "l_knee"},      {"LeftFoot", "l_ankle"},
          {"RightUpLeg", "r_hip"},    {"RightLeg", "r_knee"},
          {"RightFoot", "r_ankle"}};
}

}  // namespace ppsbed::sim::human
