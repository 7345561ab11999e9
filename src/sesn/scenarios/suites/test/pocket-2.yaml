name: test-pocket-2
description: Procedural pocket layout (width=16.10, length=24.19, pocket_width=4.38,
  pocket_depth=6.81, dead_ends=2, people=5).
seed: 30004002
bounds: [0.0, 0.0, 24.1903, 16.1036]
robot:
  start: [21.8638, 6.1256, 1.1725]
  goal: [4.6649, 8.1855]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [10.835, 9.9726]
  yaw: -1.5708
  size: [1.0, 7.8134]
- kind: shelving_unit
  shape: box
  position: [10.835, 4.5881]
  yaw: -1.5708
  size: [1.0, 7.8134]
- kind: shelving_unit
  shape: box
  position: [7.4283, 7.2803]
  yaw: -1.5708
  size: [4.3845, 1.0]
- kind: shelving_unit
  shape: box
  position: [18.4903, 2.3051]
  yaw: -1.5708
  size: [4.6102, 0.8]
speed_zones: []
people:
- route:
  - [3.488, 15.5036]
  - [3.488, 2.2163]
  speed: 0.599
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.0102, 13.5463]
  - [22.0102, 1.4471]
  speed: 0.881
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3804, 14.5411]
  - [3.3804, 1.5837]
  speed: 0.808
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.5929, 15.3579]
  - [19.5929, 2.8556]
  speed: 1.139
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.5543, 13.7409]
  - [3.5543, 2.3948]
  speed: 0.822
  radius: 0.25
  behaviour: reactive
  loop: false
