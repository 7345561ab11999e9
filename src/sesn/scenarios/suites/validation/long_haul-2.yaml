name: validation-long_haul-2
description: Procedural long_haul layout (width=12.58, length=68.56, density=0.01,
  people=5).
seed: 20005002
bounds: [0.0, 0.0, 68.5556, 12.5817]
robot:
  start: [65.663, 2.3781, -2.3219]
  goal: [2.619, 4.6596]
  step_limit: 1922
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [17.4039, 6.7183]
  radius: 0.3956
- kind: shelving_unit
  shape: box
  position: [27.0191, 10.0216]
  yaw: 3.1416
  size: [3.783, 0.8876]
- kind: pillar
  shape: circle
  position: [45.193, 2.0987]
  radius: 0.319
- kind: machine
  shape: box
  position: [54.2891, 2.8348]
  yaw: 3.1416
  size: [1.5742, 1.85]
- kind: pillar
  shape: circle
  position: [16.4968, 1.9952]
  radius: 0.3703
- kind: shelving_unit
  shape: box
  position: [51.1447, 7.4789]
  yaw: -1.5708
  size: [4.021, 1.027]
- kind: pillar
  shape: circle
  position: [9.6963, 9.8184]
  radius: 0.3835
- kind: shelving_unit
  shape: box
  position: [36.0923, 8.8696]
  yaw: 3.1416
  size: [3.1601, 1.1231]
- kind: pillar
  shape: circle
  position: [65.3077, 9.7967]
  radius: 0.2839
speed_zones:
- name: slow
  v_max: 0.59
  polygon:
  - [42.6874, 11.6112]
  - [42.6874, 7.4682]
  - [38.1322, 7.4682]
  - [38.1322, 11.6112]
people:
- route:
  - [16.566, 10.9867]
  - [15.7564, 8.348]
  - [12.7952, 2.9917]
  speed: 0.825
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [48.5764, 11.6373]
  - [49.5727, 6.4867]
  - [46.5206, 2.8032]
  speed: 0.821
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.7584, 10.8264]
  - [14.0165, 7.9064]
  - [13.857, 1.7421]
  speed: 0.93
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [31.8396, 11.1032]
  - [32.1593, 6.2324]
  - [32.2453, 2.1077]
  speed: 0.873
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [32.2675, 9.9216]
  - [30.6385, 6.1795]
  - [30.3635, 0.8177]
  speed: 0.503
  radius: 0.25
  behaviour: reactive
  loop: false
