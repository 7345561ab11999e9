name: validation-pocket-1
description: Procedural pocket layout (width=19.54, length=32.74, pocket_width=2.25,
  pocket_depth=5.62, dead_ends=0, people=2).
seed: 20004001
bounds: [0.0, 0.0, 19.5386, 32.7368]
robot:
  start: [8.4718, 2.8676, 1.0822]
  goal: [7.9665, 20.249]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [9.45, 14.8856]
  yaw: 3.1416
  size: [1.0, 6.6159]
- kind: shelving_unit
  shape: box
  position: [6.199, 14.8856]
  yaw: 3.1416
  size: [1.0, 6.6159]
- kind: shelving_unit
  shape: box
  position: [7.8245, 17.6936]
  yaw: 3.1416
  size: [2.251, 1.0]
speed_zones: []
people:
- route:
  - [17.3971, 19.5306]
  - [2.2007, 19.5306]
  speed: 1.173
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.5032, 23.3476]
  - [1.6033, 23.3476]
  speed: 0.566
  radius: 0.25
  behaviour: reactive
  loop: false
