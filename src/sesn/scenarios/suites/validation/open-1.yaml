name: validation-open-1
description: Procedural open layout (width=26.41, length=32.90, density=0.03, people=2).
seed: 20000001
bounds: [0.0, 0.0, 26.4064, 32.9004]
robot:
  start: [3.5968, 30.4757, -1.1173]
  goal: [17.6722, 2.7807]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [20.1628, 10.6514]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [10.7997, 14.8649]
  yaw: -1.5708
  size: [3.4225, 0.8249]
- kind: shelving_unit
  shape: box
  position: [8.245, 4.7597]
  yaw: -1.5708
  size: [4.6716, 0.8758]
- kind: stacked_goods
  shape: box
  position: [15.0626, 28.3668]
  yaw: -2.4683
  size: [1.0125, 0.8444]
- kind: stacked_goods
  shape: box
  position: [20.0764, 27.7273]
  yaw: -1.9368
  size: [1.2333, 1.1474]
- kind: stationary_person
  shape: circle
  position: [8.212, 26.6363]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [10.0783, 29.6215]
  yaw: -3.1416
  size: [3.3756, 0.8184]
- kind: machine
  shape: box
  position: [16.259, 21.9669]
  yaw: -3.1416
  size: [1.9353, 1.9746]
- kind: stacked_goods
  shape: box
  position: [11.3127, 19.2031]
  yaw: -2.839
  size: [1.3605, 1.2398]
- kind: stacked_goods
  shape: box
  position: [16.1271, 13.0515]
  yaw: -2.405
  size: [1.4234, 1.4169]
- kind: machine
  shape: box
  position: [16.541, 25.8414]
  yaw: -3.1416
  size: [1.9815, 1.2341]
- kind: stationary_person
  shape: circle
  position: [18.229, 18.0286]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [14.8423, 16.3846]
  radius: 0.2543
- kind: stacked_goods
  shape: box
  position: [5.1975, 21.1894]
  yaw: -2.7761
  size: [1.3782, 1.2069]
- kind: shelving_unit
  shape: box
  position: [20.3324, 30.83]
  yaw: -3.1416
  size: [4.9567, 1.1547]
- kind: machine
  shape: box
  position: [5.6268, 25.733]
  yaw: -1.5708
  size: [1.5472, 1.9236]
speed_zones: []
people:
- route:
  - [23.4602, 8.2163]
  - [11.678, 7.4197]
  - [0.7214, 7.988]
  speed: 0.711
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.061, 1.6353]
  - [14.3495, 0.9563]
  - [1.7805, 1.7005]
  speed: 1.045
  radius: 0.25
  behaviour: reactive
  loop: false
