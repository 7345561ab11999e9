name: validation-doorways-3
description: Procedural doorways layout (width=16.20, length=28.25, walls=3, door=1.34,
  density=0.01, people=1).
seed: 20002003
bounds: [0.0, 0.0, 28.2523, 16.195]
robot:
  start: [2.2278, 7.9069, 3.1009]
  goal: [25.6511, 9.046]
  step_limit: 1500
walls:
- start: [6.048, 0.0]
  end: [6.048, 11.0492]
  thickness: 0.2
- start: [6.048, 12.3941]
  end: [6.048, 16.195]
  thickness: 0.2
- start: [15.0718, 0.0]
  end: [15.0718, 13.2836]
  thickness: 0.2
- start: [15.0718, 14.6286]
  end: [15.0718, 16.195]
  thickness: 0.2
- start: [20.9592, 0.0]
  end: [20.9592, 0.9379]
  thickness: 0.2
- start: [20.9592, 2.3288]
  end: [20.9592, 8.9522]
  thickness: 0.2
- start: [20.9592, 10.2972]
  end: [20.9592, 16.195]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [3.4771, 3.9149]
  yaw: 0.8075
  size: [1.0337, 0.9507]
- kind: shelving_unit
  shape: box
  position: [9.7801, 10.8379]
  yaw: 1.5708
  size: [4.1429, 0.9304]
- kind: machine
  shape: box
  position: [17.8828, 8.6329]
  yaw: 1.5708
  size: [1.5319, 1.7712]
- kind: stacked_goods
  shape: box
  position: [24.7729, 4.3994]
  yaw: 1.3589
  size: [1.1033, 0.9944]
speed_zones: []
people:
- route:
  - [14.0049, 1.8608]
  - [13.6182, 13.9983]
  speed: 0.767
  radius: 0.25
  behaviour: reactive
  loop: false
