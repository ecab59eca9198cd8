#pragma once
// A bone map: which bone of a file (BVH clip or rigged model) plays which skeleton joint.
// File format (YAML):   bones: {<file's bone name>: <joint name>, ...}
// Every joint of skeleton.hpp must be played by exactly one bone.
#include <array>
#include <string>
#include <vector>

#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

using BoneMap = std::array<std::string, kNumJoints>;  // joint → bone name

// Reads and checks a bone map against the bones the file has (`bones`, for "did you mean").
// Unknown bone or joint names, a joint played twice or not at all: ConfigError naming the
// map file, the key and the candidates.
BoneMap readBoneMap(const std::string& path, const std::vector<std::string>& bones,
                    const std::string& bones_source);
// The same checks for a map given in code (`source` names it in messages).
BoneMap checkBoneMap(const std::vector<std::pair<std::string, std::string>>& bone_to_joint,
                     const std::vector<std::string>& bones, const std::string& source,
                     const std::string& bones_source);

// The map of the CMU motion-capture skeleton (the BVH clips of assimp-testmodels).
std::vector<std::pair<std::string, std::string>> cmuBoneMap();

}  // namespace ppsbed::sim::human
