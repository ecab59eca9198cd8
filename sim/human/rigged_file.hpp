#pragma once
// A rigged model a user brings (glTF/FBX/DAE/X with bones and weights, read by assimp),
// driven by the mannequin's skeleton through a bone map.
//
// Bone map file (YAML):  bones: {<the file's bone name>: <joint name>, ...}
// Every joint of the skeleton (skeleton.hpp) must be named by one bone; the file's other
// bones follow their nearest mapped ancestor. Sites (nose, hand tips, toes, head top) and
// capsules are fitted from the skinned vertices. The joints sit at the bones' bind-pose
// origins; the bind pose is taken as it is (R_bind_to_neutral straightens the arms).
#include <string>

#include "sim/human/mannequin.hpp"

namespace ppsbed::sim::human {

Mannequin loadRiggedFile(const std::string& path, const std::string& bone_map_path, double height);

}  // namespace ppsbed::sim::human
