# Experiment 1 of the paper (Fig. "exp_all_normal"): static target with simultaneous
# avoidance. The left hand holds x_d = (-0.3, -0.15, 0.1) m in the root frame; the human's
# right hand reaches for the robot's hand (~2.7 s), then for its forearm, then the human
# leans its head in. Valences all 0. Without avoidance the human's hand would hit the robot.
name: static_reach
description: static target, human hand then head approach (valences 0)
duration_s: 14.0
seed: 1
robot:
  position: [0.0, 0.0, 1.0]
  initial_joints_deg: {l_shoulder_pitch: -45, l_shoulder_roll: 30, l_shoulder_yaw: 20, l_elbow: 70,
                       r_shoulder_pitch: -10, r_shoulder_roll: 15, r_elbow: 30}
  head: {neck_pitch_deg: -25, eyes_tilt_deg: -5, vergence_deg: 5}
human:
  model: makehuman
  height: 1.7
  position: [-0.85, -0.1, 0.0]
  targets:
    - {part: r_hand, frame: root, p: [-0.33, -0.12, 0.12], t_arrive: 3.2, hold: 1.5, speed: 0.35}
    - {part: r_hand, frame: root, p: [-0.22, -0.16, 0.05], t_arrive: 7.2, hold: 1.5, speed: 0.3}
    - {part: head, frame: root, p: [-0.42, -0.15, 0.22], t_arrive: 11.5, hold: 1.5, speed: 0.2}
perception:
  keypoints: blazepose
  latency_s: 0.033
control:
  avoidance: true
  reference: {kind: static, target: [-0.3, -0.15, 0.1]}
