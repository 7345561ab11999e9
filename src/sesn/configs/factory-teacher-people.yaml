# factory-teacher-style.yaml with the networks reading the tracked people (sesn.observation
# PEOPLE: the nearest three the LiDAR sees, position and velocity in the robot frame; /people
# on the graph). Trained to 300k so far (docs/learning.md, What was tried 24). On the
# validation suite, 30 of the 39 collisions of What was tried 22's seed 0 (900k) came with a
# person within 0.35 m of the footprint (17 of 26 in the aisles, all in the crowds), and its
# distance from people did not grow with safety; the teacher it imitates reads where people
# are and where they walk next, while in the scan a person is a return like a shelf end.
extends: factory-teacher-style
td3:
  network:
    use_people: true               # departure: the networks read PEOPLE
