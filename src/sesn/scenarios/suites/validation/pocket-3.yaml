name: validation-pocket-3
description: Procedural pocket layout (width=16.89, length=32.46, pocket_width=2.58,
  pocket_depth=5.28, dead_ends=0, people=1).
seed: 20004003
bounds: [0.0, 0.0, 16.8885, 32.4624]
robot:
  start: [7.2686, 29.7211, -2.9958]
  goal: [6.9292, 10.7843]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [9.4842, 15.9121]
  yaw: -3.1416
  size: [1.0, 6.2802]
- kind: shelving_unit
  shape: box
  position: [5.9064, 15.9121]
  yaw: -3.1416
  size: [1.0, 6.2802]
- kind: shelving_unit
  shape: box
  position: [7.6953, 13.272]
  yaw: -3.1416
  size: [2.5779, 1.0]
speed_zones: []
people:
- route:
  - [15.0251, 21.1302]
  - [2.52, 21.1302]
  speed: 0.713
  radius: 0.25
  behaviour: reactive
  loop: false
