name: static_reach
description: static target; the hand at the palm (~2.7 s), the hand at the forearm, the head leaning in (valences 0)
duration_s: 17
seed: 1
parallel: true
rates:
  physics_hz: 1000
  control_hz: 50
  camera_hz: 30
robot:
  urdf: ""
  position: [0, 0, 1.25]
  initial_joints_deg:
    l_shoulder_pitch: -27.8
    l_shoulder_roll: 24.9
    l_shoulder_yaw: -1.8
    l_elbow: 77.5
    l_wrist_prosup: -16.3
    l_wrist_pitch: 6.5
    l_wrist_yaw: 21.7
    r_shoulder_pitch: 5
    r_shoulder_roll: 35
    r_elbow: 15
  head:
    neck_pitch_deg: -18
    neck_roll_deg: 0
    neck_yaw_deg: 0
    eyes_tilt_deg: -8
    version_deg: -8
    vergence_deg: 5
human:
  model: makehuman
  file: ""
  bone_map: ""
  rig: ""
  height: 1.6
  position: [-0.65, -0.05, 0]
  heading_deg: 0
  interpolation: minimum_jerk
  keyframes:
    []
  pelvis:
    - t: 0
      offset: [0, 0, 0]
      heading_deg: 0
    - t: 5.4
      offset: [0, 0, 0]
      heading_deg: 0
    - t: 6.2
      offset: [0.1, 0, 0]
      heading_deg: 0
    - t: 10.2
      offset: [0.1, 0, 0]
      heading_deg: 0
    - t: 10.7
      offset: [-0.15, 0, 0]
      heading_deg: 0
    - t: 11.4
      offset: [-0.15, 0.25, 0]
      heading_deg: 0
    - t: 11.8
      offset: [-0.05, 0.25, 0]
      heading_deg: 0
    - t: 12
      offset: [-0.05, 0.25, 0]
      heading_deg: 0
    - t: 15.2
      offset: [0.05, 0.1, 0]
      heading_deg: 0
    - t: 16.2
      offset: [0.05, 0.1, 0]
      heading_deg: 0
    - t: 17
      offset: [-0.05, 0.25, 0]
      heading_deg: 0
  targets:
    - part: l_hand
      frame: l_palm
      p: [0.0111, 0, -0.0634]
      t_arrive: 3.6
      hold: 1
      back: true
      speed: 0.25
      from: [0.1928, 0, -0.4532]
      start_speed: 0.4
    - part: l_hand
      frame: root
      p: [-0.244, -0.107, 0.1]
      t_arrive: 8.4
      hold: 0.8
      back: true
      speed: 0.25
      from: [-0.28, 0.22, 0.115]
      start_speed: 0.4
    - part: head
      frame: l_palm
      t_arrive: 15.4
      hold: 0.6
      back: true
      speed: 0.12
      start_speed: 0.3
      approach:
        azimuth_deg: -20
        elevation_deg: -60
        start_distance: 0.5
        overshoot: 0
        aim: [-0.0185, 0, 0]
  bvh:
    file: ""
    bone_map: ""
    scale: 0
    time_shift: 0
    rate: 1
    loop: false
    heading_deg: 0
perception:
  keypoints: blazepose
  profile: paper
  latency_s: 0.033
  valence:
    {}
  obstacle_radius_m: 0.035
  hold_s: 0.2
  oracle:
    noise_m: 0
    dropout: 0
  pose:
    hand_point: centre
    blazepose:
      model: lite
      model_dir: ""
      threads: 2
      detector_score_min: 0.5
      pose_presence_min: 0.5
      visibility_min: 0.1
      refine_from_heatmap: true
      roi_keep_hands: false
    oracle2d:
      noise_px: 1
      dropout: 0
      seed: 1
  stereo:
    roi_margin_px: 32
    rectify:
      alpha: 0.5
      recompute_tol_rad: 1e-04
      recompute_tol_m: 1e-05
      max_relative_rotation_deg: 60
      max_baseline_angle_deg: 45
    sgbm:
      num_disparities: 96
      min_disparity: 0
      block_size: 5
      p1_per_pixel: 8
      p2_per_pixel: 32
      disp12_max_diff: 1
      pre_filter_cap: 63
      uniqueness_ratio: 10
      speckle_window_size: 100
      speckle_range: 2
      mode: sgbm_3way
      lr_check_px: 0
      pad_left: true
    skeleton:
      window: 7
      step: 2
      hand_slide: 0.6
      sampling: median
      band_m: 0.06
      max_depth_m: 5
      min_confidence: 0.1
      min_valid_samples: 1
      limb_constraints: false
      hand_beyond_wrist_m: 0.05
      median_window: 9
      hold_time_s: 0.2
      obstacle_radius_m: 0.035
      valence:
        {}
      obstacle_parts:
        []
    plausibility:
      enabled: true
      image_margin_px: 3
      self_margin_m: 0.08
      background_m: 0.35
      occluder_m: 0.25
      duplicate_m: 0.06
      trunk_tolerance: 0.12
      trunk_tolerance_m: 0.04
      symmetry: 0.15
      disparity_noise_px: 0.25
      limb_tolerance: 0.2
      limb_tolerance_m: 0.05
      learn_samples: 10
      max_speed_mps: 2.5
      speed_margin_m: 0.06
      reacquire_s: 0.5
      reacquire_frames: 4
      confirm_confidence: 0.5
      new_track_confirm: true
      new_track_near_m: 0.3
      duplicate_ends_hold: true
      body_speed_mps: 1.6
      body_margin_m: 0.3
render:
  width: 320
  height: 240
  fx: 257.34
  fy: 257.34
  cx: 160
  cy: 120
  table: true
  table_height: 0.75
  table_centre: [-0.55, 0]
  table_size: [0.4, 1]
pps:
  profile: hri2018
  threshold: 0.2
  models_dir: ""
control:
  avoidance: true
  arm: left
  T_S: 0.02
  use_torso: false
  lock_torso_roll: true
  max_joint_velocity_deg: 25
  torso_max_joint_velocity_deg: 25
  real_robot_limits: true
  joint_limit_margin_deg: 0
  shoulder_cable_constraints: true
  position_weight: 1
  orientation_weight: 0.1
  damping: 1e-04
  orientation: [0, -2.2211060060879837, 2.2211060060879837]
  track_orientation: true
  avoidance_params:
    law: normalized
    gain: 1
    damping: 0.02
    activation_threshold: 0.2
    activation_cap: 0
    switch: ramp
    ramp_width: 0.05
    ramp_speed_deg: 2.865
    attack_time: 0.1
    release_time: 0.5
    sign_hold: true
    hysteresis: 0.05
  filter:
    mode: target
    trajectory_time: 1
  linearize_at: commanded
  solver: active_set
  ipopt:
    tol: 0.001
    constr_viol_tol: 1e-06
    acceptable_iter: 0
    mu_strategy: adaptive
    max_cpu_time_fraction: 0.75
    nlp_scaling_method: gradient-based
    hessian_approximation: limited-memory
    new_application_per_solve: true
  reference:
    kind: static
    target: [-0.3, -0.15, 0.1]
    circle_radius: 0.08
    circle_frequency: 0.27
    waypoints:
      []
    feedforward: true
safety:
  human_speed: 1.6
  reaction_time: 0.1
  stopping_time: 0.3
  detection_capability: 0.04
  sensing_uncertainty: 0.035
  robot_uncertainty: 0.01
output:
  video: false
