# factory-range.yaml plus people's comfort distance d_s 1.5 m (factory-style.yaml's first reward
# departure, without its continuous smoothness term, which did not move AC or jerk): does the
# style effect of What was tried 14 (safety-heavy w keeps people out of the comfort zone) hold on
# the longer LiDAR without losing its generalisation (docs/learning.md, What was tried 16)?
extends: factory-range
env:
  reward_params:
    d_s: 1.5                       # departure: people's comfort distance 1.5 m (paper: 1.0 m)
