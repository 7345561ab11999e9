# factory-footprint.yaml plus detour tasks (env.detour_share): half of the random tasks have a
# shortest path at least 1.3 times the straight line, so the episode is about the way round a
# wall through its doorway, round a shelf row or out of a pocket. In the memory runs the
# doorway, gap and shelving worlds' own tasks succeeded in 0-4 % of the training episodes after
# 500k steps (docs/learning.md, What was tried 11): the policy almost never saw the reward of a
# passage taken.
extends: factory-footprint
env:
  detour_share: 0.5                # departure: half the random tasks need a detour (ratio >= 1.3)
