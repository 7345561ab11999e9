name: empty
description: Empty 10 x 10 m room, goal 6.4 m from the start.
seed: 0
bounds: [0.0, 0.0, 10.0, 10.0]
robot:
  start: [2.0, 2.0, 0.0]
  goal: [7.0, 6.0]
  step_limit: 300
walls: []
obstacles: []
speed_zones: []
people: []
