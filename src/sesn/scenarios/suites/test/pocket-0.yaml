name: test-pocket-0
description: Procedural pocket layout (width=15.71, length=24.34, pocket_width=3.61,
  pocket_depth=4.80, dead_ends=2, people=2).
seed: 30004000
bounds: [0.0, 0.0, 24.3445, 15.705]
robot:
  start: [1.3992, 10.169, -1.8069]
  goal: [19.1922, 10.5757]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [14.4468, 7.7546]
  yaw: 1.5708
  size: [1.0, 5.8]
- kind: shelving_unit
  shape: box
  position: [14.4468, 12.3667]
  yaw: 1.5708
  size: [1.0, 5.8]
- kind: shelving_unit
  shape: box
  position: [16.8468, 10.0606]
  yaw: 1.5708
  size: [3.6121, 1.0]
- kind: shelving_unit
  shape: box
  position: [20.3712, 1.7529]
  yaw: 1.5708
  size: [3.5058, 0.8]
- kind: shelving_unit
  shape: box
  position: [22.6252, 1.7529]
  yaw: 1.5708
  size: [3.5058, 0.8]
- kind: shelving_unit
  shape: box
  position: [7.4809, 2.2551]
  yaw: 1.5708
  size: [4.5102, 0.8]
- kind: shelving_unit
  shape: box
  position: [10.3727, 2.2551]
  yaw: 1.5708
  size: [4.5102, 0.8]
speed_zones: []
people:
- route:
  - [5.9431, 1.7825]
  - [5.9431, 14.1823]
  speed: 0.844
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.6857, 0.6494]
  - [4.6857, 12.7171]
  speed: 1.165
  radius: 0.25
  behaviour: reactive
  loop: false
