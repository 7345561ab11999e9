name: validation-pocket-4
description: Procedural pocket layout (width=20.53, length=24.72, pocket_width=2.92,
  pocket_depth=5.80, dead_ends=2, people=5).
seed: 20004004
bounds: [0.0, 0.0, 24.7189, 20.5308]
robot:
  start: [1.5163, 9.0998, 2.1386]
  goal: [18.1837, 8.3442]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [12.9875, 10.7534]
  yaw: -1.5708
  size: [1.0, 6.8014]
- kind: shelving_unit
  shape: box
  position: [12.9875, 6.8379]
  yaw: -1.5708
  size: [1.0, 6.8014]
- kind: shelving_unit
  shape: box
  position: [15.8882, 8.7956]
  yaw: -1.5708
  size: [2.9155, 1.0]
- kind: shelving_unit
  shape: box
  position: [5.5394, 18.7348]
  yaw: -1.5708
  size: [3.592, 0.8]
- kind: shelving_unit
  shape: box
  position: [7.9578, 18.7348]
  yaw: -1.5708
  size: [3.592, 0.8]
- kind: shelving_unit
  shape: box
  position: [13.6337, 2.0755]
  yaw: -1.5708
  size: [4.151, 0.8]
- kind: shelving_unit
  shape: box
  position: [15.9615, 2.0755]
  yaw: -1.5708
  size: [4.151, 0.8]
speed_zones: []
people:
- route:
  - [3.6402, 19.1081]
  - [3.6402, 1.5633]
  speed: 1.04
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.4028, 19.9308]
  - [6.4028, 0.8173]
  speed: 0.719
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.2471, 19.9308]
  - [21.2471, 1.0416]
  speed: 1.065
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.0496, 19.4728]
  - [20.0496, 0.8802]
  speed: 1.071
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.8942, 19.4489]
  - [6.8942, 2.1397]
  speed: 1.024
  radius: 0.25
  behaviour: reactive
  loop: false
