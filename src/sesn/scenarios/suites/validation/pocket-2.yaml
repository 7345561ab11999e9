name: validation-pocket-2
description: Procedural pocket layout (width=24.09, length=31.92, pocket_width=2.84,
  pocket_depth=4.72, dead_ends=2, people=4).
seed: 20004002
bounds: [0.0, 0.0, 31.9227, 24.0947]
robot:
  start: [1.7398, 7.7809, -1.6207]
  goal: [22.0534, 7.5367]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [17.1971, 5.3383]
  yaw: 1.5708
  size: [1.0, 5.7183]
- kind: shelving_unit
  shape: box
  position: [17.1971, 9.18]
  yaw: 1.5708
  size: [1.0, 5.7183]
- kind: shelving_unit
  shape: box
  position: [19.5562, 7.2592]
  yaw: 1.5708
  size: [2.8416, 1.0]
- kind: shelving_unit
  shape: box
  position: [14.2538, 22.0704]
  yaw: 1.5708
  size: [4.0485, 0.8]
- kind: shelving_unit
  shape: box
  position: [16.5722, 22.0704]
  yaw: 1.5708
  size: [4.0485, 0.8]
- kind: shelving_unit
  shape: box
  position: [27.3779, 2.458]
  yaw: 1.5708
  size: [4.916, 0.8]
- kind: shelving_unit
  shape: box
  position: [29.8209, 2.458]
  yaw: 1.5708
  size: [4.916, 0.8]
speed_zones: []
people:
- route:
  - [28.6366, 1.3818]
  - [28.6366, 22.8174]
  speed: 0.496
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [24.1814, 0.7035]
  - [24.1814, 23.2795]
  speed: 0.61
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.1309, 2.7441]
  - [10.1309, 22.5509]
  speed: 0.9
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.9122, 2.9169]
  - [21.9122, 21.2278]
  speed: 1.121
  radius: 0.25
  behaviour: reactive
  loop: false
