name: test-pocket-1
description: Procedural pocket layout (width=23.40, length=31.54, pocket_width=3.63,
  pocket_depth=6.46, dead_ends=1, people=3).
seed: 30004001
bounds: [0.0, 0.0, 31.5413, 23.4012]
robot:
  start: [28.7738, 9.8588, -0.2753]
  goal: [7.0683, 10.5582]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [13.4145, 13.2032]
  yaw: -1.5708
  size: [1.0, 7.4558]
- kind: shelving_unit
  shape: box
  position: [13.4145, 8.5701]
  yaw: -1.5708
  size: [1.0, 7.4558]
- kind: shelving_unit
  shape: box
  position: [10.1866, 10.8867]
  yaw: -1.5708
  size: [3.6331, 1.0]
- kind: shelving_unit
  shape: box
  position: [24.5421, 21.0819]
  yaw: -1.5708
  size: [4.6386, 0.8]
- kind: shelving_unit
  shape: box
  position: [21.8198, 21.0819]
  yaw: -1.5708
  size: [4.6386, 0.8]
speed_zones: []
people:
- route:
  - [1.6232, 21.1524]
  - [1.6232, 2.1852]
  speed: 1.145
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.1903, 20.8041]
  - [8.1903, 1.1039]
  speed: 0.738
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.995, 21.4246]
  - [3.995, 0.7593]
  speed: 0.426
  radius: 0.25
  behaviour: oblivious
  loop: false
