# Experiment 2 of the paper as a sweep: valence of the human's hands × valence of the head,
# two seeds, on the static-target scenario with oracle perception (no rendering: each run
# takes seconds). The oracle adds 1 cm of 3D noise per axis so that the seeds differ.
#   ppsbed batch scenarios/sweeps/valence.yaml --jobs 2
name: valence
description: hand valence × head valence on static_reach (oracle perception, 13 s)
scenario: ../static_reach.yaml
set:
  - perception.keypoints=oracle
  - perception.oracle.noise_m=0.01
  - duration_s=13
parameters:
  perception.valence.l_hand,perception.valence.r_hand: [-0.5, 0.0]
  perception.valence.head: [0.0, 1.0]
seeds: [1, 2]
