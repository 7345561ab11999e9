name: test-open-4
description: Procedural open layout (width=26.88, length=37.22, density=0.01, people=3).
seed: 30000004
bounds: [0.0, 0.0, 37.2192, 26.8824]
robot:
  start: [34.2967, 24.2784, -0.751]
  goal: [2.269, 19.803]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [6.2071, 9.6203]
  yaw: 1.6797
  size: [1.538, 1.3986]
- kind: stacked_goods
  shape: box
  position: [23.7703, 12.5208]
  yaw: 3.0932
  size: [1.0814, 1.0428]
- kind: pillar
  shape: circle
  position: [4.2022, 5.1647]
  radius: 0.2886
- kind: pillar
  shape: circle
  position: [34.4659, 2.1634]
  radius: 0.3813
- kind: stacked_goods
  shape: box
  position: [25.5013, 2.2725]
  yaw: 2.6125
  size: [1.1983, 0.9775]
- kind: stacked_goods
  shape: box
  position: [31.9048, 5.744]
  yaw: 1.856
  size: [1.3872, 1.2086]
- kind: machine
  shape: box
  position: [18.74, 21.0374]
  yaw: 3.1416
  size: [1.5375, 1.366]
- kind: shelving_unit
  shape: box
  position: [32.9958, 17.2099]
  yaw: 3.1416
  size: [3.4427, 1.1372]
- kind: stationary_person
  shape: circle
  position: [21.6855, 17.9414]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [10.8142, 8.2091]
  yaw: 1.8919
  size: [1.5952, 1.3882]
- kind: shelving_unit
  shape: box
  position: [18.0457, 10.4553]
  yaw: 3.1416
  size: [3.168, 1.0307]
speed_zones:
- name: slow
  v_max: 0.42
  polygon:
  - [35.9188, 5.9749]
  - [35.9188, 12.68]
  - [30.2503, 12.68]
  - [30.2503, 5.9749]
people:
- route:
  - [18.3895, 6.0317]
  - [8.4272, 5.0159]
  speed: 1.195
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.7058, 7.4741]
  - [12.9413, 7.4906]
  speed: 0.567
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [14.4488, 2.0283]
  - [11.0509, 17.118]
  - [13.2789, 25.9917]
  speed: 1.13
  radius: 0.25
  behaviour: reactive
  loop: false
