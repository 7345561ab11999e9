# factory-teacher-style.yaml with the networks reading the tracked people (sesn.observation
# PEOPLE: the nearest three the LiDAR sees, position and velocity in the robot frame; /people
# on the graph). Why: on the validation suite, 30 of the 39 collisions of What was tried 22's
# seed 0 (900k) came with a person within 0.35 m of the footprint (17 of 26 in the aisles, all
# in the crowds), and its distance from people did not grow with safety; the teacher it
# imitates reads where people are and where they walk next, while in the scan a person is a
# return like a shelf end.
# Measured (docs/learning.md, What was tried 24; three seeds of 1M, 75 min each): test mean SR
# 70 / 71 / 80 % against 81 / 75 / 72 % without it; the collisions with people stay.
extends: factory-teacher-style
td3:
  network:
    use_people: true               # departure: the networks read PEOPLE
