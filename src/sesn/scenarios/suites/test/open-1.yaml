name: test-open-1
description: Procedural open layout (width=27.60, length=35.67, density=0.01, people=7).
seed: 30000001
bounds: [0.0, 0.0, 27.6035, 35.673]
robot:
  start: [15.0703, 32.863, -2.1218]
  goal: [2.5848, 1.6664]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [20.4582, 16.5939]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [12.9823, 17.9294]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [10.4256, 15.788]
  radius: 0.3381
- kind: shelving_unit
  shape: box
  position: [8.2601, 26.0243]
  yaw: -3.1416
  size: [4.5607, 1.0264]
- kind: stacked_goods
  shape: box
  position: [15.5821, 18.5074]
  yaw: -2.0289
  size: [1.102, 1.1008]
- kind: shelving_unit
  shape: box
  position: [9.0839, 22.4742]
  yaw: -1.5708
  size: [3.5903, 0.9697]
- kind: pillar
  shape: circle
  position: [24.3088, 4.1846]
  radius: 0.3857
- kind: machine
  shape: box
  position: [23.2948, 7.0729]
  yaw: -3.1416
  size: [1.5173, 1.7128]
- kind: shelving_unit
  shape: box
  position: [16.1304, 24.0106]
  yaw: -3.1416
  size: [3.4664, 0.8055]
- kind: machine
  shape: box
  position: [15.9625, 6.5082]
  yaw: -1.5708
  size: [1.8867, 1.9753]
- kind: stacked_goods
  shape: box
  position: [18.3185, 17.6886]
  yaw: -2.0453
  size: [1.3249, 1.0834]
- kind: stacked_goods
  shape: box
  position: [19.9725, 8.7261]
  yaw: -2.3018
  size: [1.3044, 1.2321]
- kind: pillar
  shape: circle
  position: [8.2329, 5.9833]
  radius: 0.2789
- kind: shelving_unit
  shape: box
  position: [4.9195, 18.6068]
  yaw: -1.5708
  size: [3.091, 1.1033]
speed_zones: []
people:
- route:
  - [26.0075, 11.8875]
  - [16.7695, 9.4946]
  - [1.6308, 10.364]
  speed: 0.836
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.7987, 2.6728]
  - [14.6701, 3.5276]
  - [2.4819, 0.6]
  speed: 1.094
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.9222, 24.8769]
  - [11.2098, 19.2016]
  speed: 1.061
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [24.8973, 27.2499]
  - [14.8174, 26.9374]
  - [2.0022, 27.6887]
  speed: 0.506
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [26.6311, 13.201]
  - [9.1816, 13.4966]
  - [2.7538, 15.8482]
  speed: 0.529
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.6237, 28.6811]
  - [9.7926, 27.0922]
  - [2.6358, 27.0381]
  speed: 1.199
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.144, 18.3397]
  - [7.743, 11.1745]
  speed: 0.973
  radius: 0.25
  behaviour: reactive
  loop: false
