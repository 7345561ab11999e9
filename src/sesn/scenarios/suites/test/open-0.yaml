name: test-open-0
description: Procedural open layout (width=28.66, length=31.92, density=0.01, people=0).
seed: 30000000
bounds: [0.0, 0.0, 31.9249, 28.6632]
robot:
  start: [29.6093, 3.7899, -0.1685]
  goal: [2.904, 19.6364]
  step_limit: 1500
walls: []
obstacles:
- kind: machine
  shape: box
  position: [9.2649, 22.7345]
  yaw: 3.1416
  size: [1.7166, 1.8213]
- kind: machine
  shape: box
  position: [15.3368, 2.2317]
  yaw: 3.1416
  size: [2.3352, 1.6123]
- kind: stacked_goods
  shape: box
  position: [21.997, 16.5248]
  yaw: 2.1019
  size: [1.0205, 0.9748]
- kind: pillar
  shape: circle
  position: [29.196, 9.6608]
  radius: 0.3624
- kind: shelving_unit
  shape: box
  position: [16.9472, 17.8563]
  yaw: 1.5708
  size: [3.3753, 1.121]
- kind: shelving_unit
  shape: box
  position: [13.4497, 17.5172]
  yaw: 1.5708
  size: [4.3728, 1.088]
- kind: stacked_goods
  shape: box
  position: [25.6104, 14.5369]
  yaw: 2.4662
  size: [1.1215, 0.9171]
- kind: stacked_goods
  shape: box
  position: [7.8127, 2.8972]
  yaw: 2.4855
  size: [1.5261, 1.5254]
speed_zones:
- name: slow
  v_max: 0.54
  polygon:
  - [22.1378, 13.8994]
  - [22.1378, 21.2264]
  - [16.2501, 21.2264]
  - [16.2501, 13.8994]
people: []
