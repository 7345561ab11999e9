name: test-pocket-3
description: Procedural pocket layout (width=17.78, length=26.99, pocket_width=2.30,
  pocket_depth=3.06, dead_ends=0, people=1).
seed: 30004003
bounds: [0.0, 0.0, 26.9871, 17.7819]
robot:
  start: [1.5247, 6.4616, -2.8679]
  goal: [20.0095, 6.4899]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [15.4034, 7.7564]
  yaw: -1.5708
  size: [1.0, 4.0628]
- kind: shelving_unit
  shape: box
  position: [15.4034, 4.46]
  yaw: -1.5708
  size: [1.0, 4.0628]
- kind: shelving_unit
  shape: box
  position: [16.9348, 6.1082]
  yaw: -1.5708
  size: [2.2964, 1.0]
speed_zones: []
people:
- route:
  - [10.2739, 15.0627]
  - [10.2739, 1.4027]
  speed: 0.689
  radius: 0.25
  behaviour: reactive
  loop: false
