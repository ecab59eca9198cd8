# Experiment 2 of the paper (Fig. "exp_all_dif"): modulation for different body parts.
# Same task as static_reach; the human's hands are attenuated (valence -0.5) and the head is
# boosted (+1.0). The hand comes close to the end-effector and forearm early (< 5 s) and only
# just drives the activation over 0.2: small bound changes, the task still succeeds. At
# ~22 s the head leans into the end-effector's PPS: a strong response, the robot gives up the
# target and keeps a margin from the head. The head leans in from the palm side (the side the
# palm's receptive fields face): from above the hand it would stay outside them.
name: hand_vs_head
description: valences hands -0.5, head +1.0; hand close early, head leaning in at ~22 s
duration_s: 26.0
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
    - {part: l_hand, frame: root, p: [-0.34, -0.07, 0.13], t_arrive: 3.5, hold: 1.5, speed: 0.2}
    - {part: head, frame: root, p: [-0.33, -0.04, 0.13], t_arrive: 22.0, hold: 2.0, speed: 0.15}
perception:
  keypoints: blazepose
  latency_s: 0.033
  valence: {l_hand: -0.5, r_hand: -0.5, head: 1.0}
control:
  avoidance: true
  avoidance_params: {gain: 0.2}
  reference: {kind: static, target: [-0.3, -0.15, 0.1]}
