# Experiment 1 of the paper (Fig. "exp_all_normal"): static target with simultaneous
# avoidance. The left hand holds x_d = (-0.3, -0.15, 0.1) m in the root frame. The human's
# left hand comes at the robot's palm (~2.7 s), then down onto its forearm, then the human
# leans its head in. Valences all 0. Without avoidance each approach touches the robot.
#
# Set-up: the iCub stands on a platform (root 1.25 m above the floor) so that a 1.6 m
# person's head and the robot's own hand are both in its eyes' 320 x 240 view.
name: static_reach
description: static target; human hand to the palm, hand onto the forearm, head leaning in (valences 0)
duration_s: 16.0
seed: 1
robot:
  position: [0.0, 0.0, 1.25]
  # The left hand starts at x_d, palm inwards (the pose the controller converges to).
  initial_joints_deg: {l_shoulder_pitch: -27.8, l_shoulder_roll: 24.9, l_shoulder_yaw: -1.8, l_elbow: 77.5,
                       l_wrist_prosup: -16.3, l_wrist_pitch: 6.5, l_wrist_yaw: 21.7,
                       r_shoulder_pitch: 5, r_shoulder_roll: 35, r_elbow: 15}
  head: {neck_pitch_deg: -18, eyes_tilt_deg: -8, version_deg: -8, vergence_deg: 5}
human:
  model: makehuman
  height: 1.6
  position: [-0.70, -0.15, 0.0]
  targets:
    - {part: l_hand, frame: root, p: [-0.33, -0.09, 0.12], t_arrive: 2.9, hold: 1.5, speed: 0.2}
    - {part: l_hand, frame: root, p: [-0.20, -0.15, 0.22], t_arrive: 7.5, hold: 1.5, speed: 0.2}
    - {part: head, frame: root, p: [-0.38, -0.10, 0.24], t_arrive: 13.0, hold: 1.5, speed: 0.15}
perception:
  keypoints: blazepose
  latency_s: 0.033
control:
  avoidance: true
  avoidance_params: {gain: 0.2}
  reference: {kind: static, target: [-0.3, -0.15, 0.1]}
