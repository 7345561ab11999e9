# Experiment of docs/learning.md, What was tried 7 (measured no better than factory.yaml; kept so
# the runs can be repeated): factory.yaml plus geodesic progress for r_g and more episodes on the
# doorway, gap, aisle and pocket worlds. The vector-critic run of item 7 adds `critic: vector`
# under td3.
extends: factory
env:
  reward_params:
    progress: geodesic             # departure: r_g differences the shortest path length
  layout_weights: {doorways: 2.0, gap: 2.0, shelving: 2.0, pocket: 1.5, long_haul: 0.5, training: 0.5}
