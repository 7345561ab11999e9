name: test-pocket-4
description: Procedural pocket layout (width=15.17, length=32.60, pocket_width=4.23,
  pocket_depth=4.61, dead_ends=1, people=4).
seed: 30004004
bounds: [0.0, 0.0, 32.6025, 15.172]
robot:
  start: [2.8526, 10.8855, -1.1449]
  goal: [19.6949, 11.3825]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [15.1, 13.0256]
  yaw: -1.5708
  size: [1.0, 5.6083]
- kind: shelving_unit
  shape: box
  position: [15.1, 7.7931]
  yaw: -1.5708
  size: [1.0, 5.6083]
- kind: shelving_unit
  shape: box
  position: [17.4042, 10.4094]
  yaw: -1.5708
  size: [4.2325, 1.0]
- kind: shelving_unit
  shape: box
  position: [27.2565, 2.1997]
  yaw: -1.5708
  size: [4.3995, 0.8]
- kind: shelving_unit
  shape: box
  position: [29.9326, 2.1997]
  yaw: -1.5708
  size: [4.3995, 0.8]
speed_zones: []
people:
- route:
  - [3.0863, 13.0046]
  - [3.0863, 1.4779]
  speed: 0.861
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.284, 13.847]
  - [4.284, 0.8419]
  speed: 0.489
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.7787, 14.0112]
  - [24.7787, 1.7123]
  speed: 0.705
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [10.9243, 13.6348]
  - [10.9243, 2.1292]
  speed: 0.543
  radius: 0.25
  behaviour: reactive
  loop: false
