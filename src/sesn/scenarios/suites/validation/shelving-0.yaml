name: validation-shelving-0
description: Procedural shelving layout (width=16.82, length=31.81, aisle=2.28, rack_depth=1.06,
  people=5).
seed: 20001000
bounds: [0.0, 0.0, 31.8127, 16.8152]
robot:
  start: [1.7672, 14.7998, -2.9264]
  goal: [30.6934, 4.6919]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [5.8018, 3.0242]
  yaw: 1.5708
  size: [1.0555, 4.1549]
- kind: shelving_unit
  shape: box
  position: [12.111, 3.0242]
  yaw: 1.5708
  size: [1.0555, 4.5784]
- kind: shelving_unit
  shape: box
  position: [17.1401, 3.0242]
  yaw: 1.5708
  size: [1.0555, 5.4798]
- kind: shelving_unit
  shape: box
  position: [22.7904, 3.0242]
  yaw: 1.5708
  size: [1.0555, 5.8208]
- kind: shelving_unit
  shape: box
  position: [27.523, 3.0242]
  yaw: 1.5708
  size: [1.0555, 3.6444]
- kind: shelving_unit
  shape: box
  position: [30.5789, 3.0242]
  yaw: 1.5708
  size: [1.0555, 2.4675]
- kind: shelving_unit
  shape: box
  position: [5.3018, 6.3596]
  yaw: 1.5708
  size: [1.0555, 3.1548]
- kind: shelving_unit
  shape: box
  position: [11.199, 6.3596]
  yaw: 1.5708
  size: [1.0555, 5.3797]
- kind: shelving_unit
  shape: box
  position: [15.7301, 6.3596]
  yaw: 1.5708
  size: [1.0555, 3.6825]
- kind: shelving_unit
  shape: box
  position: [21.8814, 6.3596]
  yaw: 1.5708
  size: [1.0555, 4.8254]
- kind: shelving_unit
  shape: box
  position: [26.0743, 6.3596]
  yaw: 1.5708
  size: [1.0555, 3.5604]
- kind: shelving_unit
  shape: box
  position: [29.8336, 6.3596]
  yaw: 1.5708
  size: [1.0555, 3.9582]
- kind: shelving_unit
  shape: box
  position: [6.0656, 9.6949]
  yaw: 1.5708
  size: [1.0555, 4.6825]
- kind: shelving_unit
  shape: box
  position: [11.294, 9.6949]
  yaw: 1.5708
  size: [1.0555, 5.7742]
- kind: shelving_unit
  shape: box
  position: [16.1923, 9.6949]
  yaw: 1.5708
  size: [1.0555, 4.0224]
- kind: shelving_unit
  shape: box
  position: [20.1659, 9.6949]
  yaw: 1.5708
  size: [1.0555, 3.925]
- kind: shelving_unit
  shape: box
  position: [25.0426, 9.6949]
  yaw: 1.5708
  size: [1.0555, 5.8284]
- kind: shelving_unit
  shape: box
  position: [29.7146, 9.6949]
  yaw: 1.5708
  size: [1.0555, 3.5155]
- kind: shelving_unit
  shape: box
  position: [5.642, 13.0303]
  yaw: 1.5708
  size: [1.0555, 3.8353]
- kind: shelving_unit
  shape: box
  position: [10.5099, 13.0303]
  yaw: 1.5708
  size: [1.0555, 5.9005]
- kind: shelving_unit
  shape: box
  position: [17.4494, 13.0303]
  yaw: 1.5708
  size: [1.0555, 4.6199]
- kind: shelving_unit
  shape: box
  position: [21.7771, 13.0303]
  yaw: 1.5708
  size: [1.0555, 4.0355]
- kind: shelving_unit
  shape: box
  position: [26.4056, 13.0303]
  yaw: 1.5708
  size: [1.0555, 5.2216]
- kind: shelving_unit
  shape: box
  position: [31.1097, 13.0303]
  yaw: 1.5708
  size: [1.0555, 1.406]
speed_zones: []
people:
- route:
  - [1.9588, 2.6255]
  - [1.9588, 14.3181]
  speed: 1.044
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.4304, 11.2807]
  - [18.0823, 11.2807]
  speed: 0.831
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [7.9207, 11.5117]
  - [10.999, 11.5117]
  speed: 0.722
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.6117, 11.2538]
  - [18.593, 11.2538]
  speed: 0.49
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.9944, 0.9762]
  - [1.9944, 14.5381]
  speed: 0.667
  radius: 0.25
  behaviour: oblivious
  loop: false
