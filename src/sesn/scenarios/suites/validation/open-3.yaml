name: validation-open-3
description: Procedural open layout (width=27.73, length=37.04, density=0.01, people=2).
seed: 20000003
bounds: [0.0, 0.0, 27.7343, 37.0367]
robot:
  start: [25.0022, 1.9913, -1.1803]
  goal: [13.6823, 35.2136]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [4.8891, 25.1394]
  yaw: 2.3823
  size: [1.1423, 0.9508]
- kind: stationary_person
  shape: circle
  position: [6.6312, 27.8559]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [16.408, 16.7464]
  yaw: 1.6964
  size: [1.2137, 1.1988]
- kind: machine
  shape: box
  position: [25.3662, 18.7229]
  yaw: 3.1416
  size: [1.8868, 1.5446]
- kind: stacked_goods
  shape: box
  position: [12.6528, 30.2967]
  yaw: 3.1406
  size: [1.1804, 0.9865]
- kind: shelving_unit
  shape: box
  position: [18.334, 31.7544]
  yaw: 3.1416
  size: [3.4213, 1.1172]
speed_zones: []
people:
- route:
  - [27.1343, 23.4472]
  - [16.9757, 22.7296]
  - [1.1625, 21.7617]
  speed: 0.572
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.7411, 7.9387]
  - [9.9561, 7.8206]
  - [1.061, 8.4599]
  speed: 1.069
  radius: 0.25
  behaviour: reactive
  loop: false
