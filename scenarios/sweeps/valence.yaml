# Experiment 2 of the paper as a sweep: valence of the human's hands × valence of the head,
# two seeds, on the static-target scenario (hand to the palm, onto the forearm, head leaning
# in at ~13 s) with oracle perception: no rendering, each 16 s run takes about a second.
# The oracle adds 1 cm of 3D noise per axis so that the seeds differ.
#   ppsbed batch scenarios/sweeps/valence.yaml --jobs 2
name: valence
description: hand valence × head valence on static_reach (oracle perception)
scenario: ../static_reach.yaml
set:
  - perception.keypoints=oracle
  - perception.oracle.noise_m=0.01
parameters:
  perception.valence.l_hand,perception.valence.r_hand: [-0.5, 0.0]
  perception.valence.head: [0.0, 1.0]
seeds: [1, 2]
