# Rig of the MakeHuman mesh, fitted by `ppsbed human --fit-rig` (sim/human/makehuman.cpp).
# Frame H (x forward, y left, z up, m) after the axis change x_H = z_mesh, y_H = x_mesh,
# z_H = y_mesh and the offset below; bind pose (A-pose), unscaled.
mesh: Collada/human.zae
vertices: 15593
height: 1.6594
offset: [-0.0154, -0.0000, -0.0005]
joints:
  pelvis: [0.0185, 0.0000, 0.8795]
  spine: [-0.0067, 0.0000, 0.9956]
  chest: [-0.0118, 0.0000, 1.1948]
  neck: [0.0004, 0.0000, 1.3856]
  head: [0.0375, 0.0000, 1.4603]
  l_shoulder: [-0.0036, 0.1972, 1.3441]
  l_elbow: [0.0570, 0.3489, 1.1326]
  l_wrist: [0.1841, 0.4562, 1.0040]
  r_shoulder: [-0.0036, -0.1972, 1.3441]
  r_elbow: [0.0575, -0.3495, 1.1317]
  r_wrist: [0.1850, -0.4554, 1.0014]
  l_hip: [0.0185, 0.0931, 0.8463]
  l_knee: [0.0176, 0.1429, 0.4729]
  l_ankle: [-0.0045, 0.1825, 0.0747]
  r_hip: [0.0185, -0.0931, 0.8463]
  r_knee: [0.0176, -0.1429, 0.4729]
  r_ankle: [-0.0045, -0.1825, 0.0747]
sites:
  nose: [0.1442, 0.0000, 1.5156]
  head_top: [0.0395, 0.0000, 1.6594]
  l_hand_tip: [0.2594, 0.5258, 0.8910]
  r_hand_tip: [0.2611, -0.5258, 0.8886]
  l_toe: [0.1568, 0.1825, 0.0332]
  r_toe: [0.1568, -0.1825, 0.0332]
capsules:
  head: {joint: head, a: [0.0551, 0.0000, 1.4834], b: [0.0551, 0.0000, 1.5824], radius: 0.0770}
  neck: {joint: neck, a: [0.0004, 0.0000, 1.3856], b: [0.0375, 0.0000, 1.4603], radius: 0.0667}
  torso: {joint: spine, a: [0.0168, 0.0000, 0.9270], b: [0.0050, 0.0000, 1.2590], radius: 0.1584}
  l_upper_arm: {joint: l_shoulder, a: [-0.0036, 0.1972, 1.3441], b: [0.0570, 0.3489, 1.1326], radius: 0.0767}
  r_upper_arm: {joint: r_shoulder, a: [-0.0036, -0.1972, 1.3441], b: [0.0575, -0.3495, 1.1317], radius: 0.0768}
  l_forearm: {joint: l_elbow, a: [0.0570, 0.3489, 1.1326], b: [0.1841, 0.4562, 1.0040], radius: 0.0375}
  r_forearm: {joint: r_elbow, a: [0.0575, -0.3495, 1.1317], b: [0.1850, -0.4554, 1.0014], radius: 0.0374}
  l_hand: {joint: l_wrist, a: [0.1841, 0.4562, 1.0040], b: [0.2275, 0.4964, 0.9388], radius: 0.0645}
  r_hand: {joint: r_wrist, a: [0.1850, -0.4554, 1.0014], b: [0.2292, -0.4963, 0.9358], radius: 0.0641}
  l_thigh: {joint: l_hip, a: [0.0185, 0.0931, 0.8463], b: [0.0176, 0.1429, 0.4729], radius: 0.0884}
  r_thigh: {joint: r_hip, a: [0.0185, -0.0931, 0.8463], b: [0.0176, -0.1429, 0.4729], radius: 0.0875}
  l_shank: {joint: l_knee, a: [0.0176, 0.1429, 0.4729], b: [-0.0045, 0.1825, 0.0747], radius: 0.0573}
  r_shank: {joint: r_knee, a: [0.0176, -0.1429, 0.4729], b: [-0.0045, -0.1825, 0.0747], radius: 0.0573}
