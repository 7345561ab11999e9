name: test-shelving-1
description: Procedural shelving layout (width=19.70, length=27.40, aisle=1.66, rack_depth=1.43,
  people=5).
seed: 30001001
bounds: [0.0, 0.0, 27.3986, 19.7002]
robot:
  start: [24.5687, 2.7804, 0.1731]
  goal: [1.6428, 13.4182]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [20.4088, 2.6008]
  yaw: 1.5708
  size: [1.4324, 4.7465]
- kind: shelving_unit
  shape: box
  position: [15.2268, 2.6008]
  yaw: 1.5708
  size: [1.4324, 5.6175]
- kind: shelving_unit
  shape: box
  position: [10.8985, 2.6008]
  yaw: 1.5708
  size: [1.4324, 3.0391]
- kind: shelving_unit
  shape: box
  position: [6.6826, 2.6008]
  yaw: 1.5708
  size: [1.4324, 5.3927]
- kind: shelving_unit
  shape: box
  position: [1.1133, 2.6008]
  yaw: 1.5708
  size: [1.4324, 2.2267]
- kind: shelving_unit
  shape: box
  position: [20.8621, 5.6915]
  yaw: 1.5708
  size: [1.4324, 3.84]
- kind: shelving_unit
  shape: box
  position: [16.0506, 5.6915]
  yaw: 1.5708
  size: [1.4324, 5.783]
- kind: shelving_unit
  shape: box
  position: [9.067, 5.6915]
  yaw: 1.5708
  size: [1.4324, 4.7478]
- kind: shelving_unit
  shape: box
  position: [3.8522, 5.6915]
  yaw: 1.5708
  size: [1.4324, 5.6819]
- kind: shelving_unit
  shape: box
  position: [21.0816, 8.7822]
  yaw: 1.5708
  size: [1.4324, 3.4009]
- kind: shelving_unit
  shape: box
  position: [17.1052, 8.7822]
  yaw: 1.5708
  size: [1.4324, 4.5519]
- kind: shelving_unit
  shape: box
  position: [10.3684, 8.7822]
  yaw: 1.5708
  size: [1.4324, 5.8336]
- kind: shelving_unit
  shape: box
  position: [3.1081, 8.7822]
  yaw: 1.5708
  size: [1.4324, 5.4788]
- kind: shelving_unit
  shape: box
  position: [20.6504, 11.8729]
  yaw: 1.5708
  size: [1.4324, 4.2633]
- kind: shelving_unit
  shape: box
  position: [16.3322, 11.8729]
  yaw: 1.5708
  size: [1.4324, 4.3732]
- kind: shelving_unit
  shape: box
  position: [12.1087, 11.8729]
  yaw: 1.5708
  size: [1.4324, 4.0737]
- kind: shelving_unit
  shape: box
  position: [8.1848, 11.8729]
  yaw: 1.5708
  size: [1.4324, 3.774]
- kind: shelving_unit
  shape: box
  position: [2.2673, 11.8729]
  yaw: 1.5708
  size: [1.4324, 4.5346]
- kind: shelving_unit
  shape: box
  position: [21.0787, 14.9635]
  yaw: 1.5708
  size: [1.4324, 3.4067]
- kind: shelving_unit
  shape: box
  position: [17.1494, 14.9635]
  yaw: 1.5708
  size: [1.4324, 4.452]
- kind: shelving_unit
  shape: box
  position: [13.3806, 14.9635]
  yaw: 1.5708
  size: [1.4324, 3.0857]
- kind: shelving_unit
  shape: box
  position: [7.0905, 14.9635]
  yaw: 1.5708
  size: [1.4324, 5.6705]
- kind: shelving_unit
  shape: box
  position: [1.1664, 14.9635]
  yaw: 1.5708
  size: [1.4324, 2.3328]
speed_zones: []
people:
- route:
  - [22.077, 10.2909]
  - [15.3983, 10.2909]
  speed: 0.863
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.7938, 1.543]
  - [25.7938, 16.9514]
  speed: 0.675
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [10.1337, 7.3237]
  - [0.6, 7.3237]
  speed: 0.905
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.0629, 7.3147]
  - [6.0056, 7.3147]
  speed: 0.879
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.8264, 1.4838]
  - [23.8264, 17.5223]
  speed: 0.791
  radius: 0.25
  behaviour: reactive
  loop: false
