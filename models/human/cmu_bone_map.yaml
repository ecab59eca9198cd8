# Bone map of the CMU motion-capture skeleton (cgspeed BVH conversion): file bone -> joint.
bones:
  Hips: pelvis
  LowerBack: spine
  Spine1: chest
  Neck: neck
  Head: head
  LeftArm: l_shoulder
  LeftForeArm: l_elbow
  LeftHand: l_wrist
  RightArm: r_shoulder
  RightForeArm: r_elbow
  RightHand: r_wrist
  LeftUpLeg: l_hip
  LeftLeg: l_knee
  LeftFoot: l_ankle
  RightUpLeg: r_hip
  RightLeg: r_knee
  RightFoot: r_ankle
