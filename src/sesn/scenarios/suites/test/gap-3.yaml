name: test-gap-3
description: Procedural gap layout (width=21.34, length=26.63, gap=1.41, density=0.00,
  people=0).
seed: 30003003
bounds: [0.0, 0.0, 21.3363, 26.6257]
robot:
  start: [3.6164, 24.0411, -0.3394]
  goal: [9.1327, 2.9918]
  step_limit: 1500
walls:
- start: [0.0, 13.1475]
  end: [10.7041, 13.1475]
  thickness: 0.2
- start: [12.1178, 13.1475]
  end: [21.3363, 13.1475]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [14.1194, 20.0008]
  yaw: -0.3866
  size: [1.2277, 1.0751]
- kind: machine
  shape: box
  position: [10.1585, 4.6454]
  yaw: -0.0
  size: [1.5192, 1.5357]
speed_zones: []
people: []
