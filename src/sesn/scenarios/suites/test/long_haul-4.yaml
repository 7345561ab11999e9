name: test-long_haul-4
description: Procedural long_haul layout (width=16.12, length=67.29, density=0.01,
  people=10).
seed: 30005004
bounds: [0.0, 0.0, 67.2925, 16.1224]
robot:
  start: [65.6196, 5.1398, 1.126]
  goal: [2.7264, 4.4946]
  step_limit: 1971
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [13.1623, 4.0415]
  yaw: -1.5708
  size: [4.2387, 1.0638]
- kind: machine
  shape: box
  position: [19.8956, 12.0832]
  yaw: 3.1416
  size: [1.886, 1.929]
- kind: stacked_goods
  shape: box
  position: [39.2187, 2.8121]
  yaw: -1.8006
  size: [1.1697, 1.1669]
- kind: stacked_goods
  shape: box
  position: [42.5455, 10.8229]
  yaw: -2.3489
  size: [1.2727, 1.0565]
- kind: shelving_unit
  shape: box
  position: [30.5323, 6.0757]
  yaw: -1.5708
  size: [4.0656, 1.19]
- kind: shelving_unit
  shape: box
  position: [46.2031, 13.654]
  yaw: 3.1416
  size: [4.2643, 1.0343]
- kind: stationary_person
  shape: circle
  position: [2.9733, 10.3305]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [22.0457, 7.4186]
  radius: 0.3942
- kind: shelving_unit
  shape: box
  position: [57.3345, 5.6844]
  yaw: -1.5708
  size: [3.4262, 1.0852]
- kind: pillar
  shape: circle
  position: [8.692, 10.8639]
  radius: 0.3053
- kind: stacked_goods
  shape: box
  position: [5.9222, 11.2859]
  yaw: -2.4089
  size: [1.1821, 0.9847]
- kind: machine
  shape: box
  position: [35.7465, 13.5155]
  yaw: -1.5708
  size: [1.8961, 1.942]
speed_zones: []
people:
- route:
  - [28.1548, 2.9366]
  - [20.4719, 1.1241]
  speed: 0.528
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.758, 14.942]
  - [3.6818, 14.5262]
  speed: 0.922
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.9113, 3.5596]
  - [15.7336, 4.0905]
  speed: 0.501
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.8371, 15.128]
  - [11.5804, 6.9066]
  - [9.2716, 1.6355]
  speed: 0.604
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [52.7796, 4.5795]
  - [48.6332, 4.049]
  speed: 0.834
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.5604, 14.9173]
  - [11.3136, 5.5279]
  - [8.7953, 2.3246]
  speed: 0.666
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [50.5962, 10.6808]
  - [44.6929, 10.1937]
  speed: 0.816
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.8783, 12.365]
  - [4.7387, 13.3894]
  speed: 0.543
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.3845, 15.5224]
  - [18.1769, 8.1645]
  - [18.5657, 2.4843]
  speed: 0.892
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [51.2504, 14.732]
  - [53.7089, 5.6797]
  - [52.5665, 2.1626]
  speed: 0.756
  radius: 0.25
  behaviour: reactive
  loop: false
