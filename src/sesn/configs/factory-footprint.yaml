# factory-geodesic.yaml plus two changes aimed at the doorway and gap worlds (docs/learning.md,
# What was tried 11): r_c measures the LiDAR returns to the footprint rectangle (reward
# proximity: footprint), so a robot centred in a 1.2 m doorway is no longer charged r_c = -10
# per step, and a training episode ends after 3x the full-speed steps of its shortest path plus
# 100 (env time_limit), so that runs stuck in front of a door stop early and the next episode
# starts somewhere else (in the memory and geodesic runs, timeouts took 52-62 % of the steps).
# No pose history: the three factory-memory runs refuse openings that the three
# factory-geodesic runs drive through (sesn probe, What was tried 11).
extends: factory-geodesic
env:
  reward_params:
    proximity: footprint           # departure: r_c's l from the returns to the footprint
  time_limit: 3.0                  # departure: training episodes end at 3x the shortest time + 100
