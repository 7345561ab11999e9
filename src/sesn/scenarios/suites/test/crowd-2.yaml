name: test-crowd-2
description: Procedural crowd layout (width=18.43, length=27.42, density=0.00, people=15).
seed: 30006002
bounds: [0.0, 0.0, 27.4185, 18.4304]
robot:
  start: [25.2588, 4.3557, -0.5319]
  goal: [2.6188, 15.2159]
  step_limit: 1500
walls: []
obstacles: []
speed_zones: []
people:
- route:
  - [20.1071, 12.9452]
  - [11.8699, 12.1017]
  speed: 0.783
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [16.4336, 12.6161]
  - [11.9477, 11.4144]
  speed: 0.415
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.8022, 0.8302]
  - [10.3775, 6.7348]
  - [11.8196, 15.5034]
  speed: 0.871
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.1291, 2.4906]
  - [4.9375, 9.5038]
  - [2.8283, 16.6016]
  speed: 0.417
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [13.2843, 13.7616]
  - [4.8529, 12.3945]
  speed: 1.074
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [15.954, 2.9687]
  - [13.4162, 12.0093]
  - [17.0815, 17.7042]
  speed: 0.965
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [20.0955, 1.9097]
  - [12.6042, 1.5272]
  speed: 0.562
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.8078, 0.7851]
  - [8.6908, 9.2469]
  - [8.627, 15.8323]
  speed: 0.547
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [18.9225, 2.9579]
  - [18.3099, 6.8549]
  - [18.2453, 16.9953]
  speed: 0.777
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.4852, 13.7895]
  - [11.9226, 15.2839]
  speed: 0.724
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [13.0845, 2.5749]
  - [13.4491, 11.3932]
  - [14.6188, 15.5003]
  speed: 0.563
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.8622, 15.7139]
  - [14.7777, 13.8612]
  speed: 0.536
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.2297, 2.4987]
  - [1.6332, 5.6887]
  - [1.1823, 15.6257]
  speed: 0.983
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.8598, 5.1204]
  - [13.0821, 6.0834]
  speed: 1.04
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [8.4421, 6.23]
  - [1.9237, 7.213]
  speed: 0.427
  radius: 0.25
  behaviour: reactive
  loop: false
