name: validation-gap-0
description: Procedural gap layout (width=16.77, length=25.48, gap=1.53, density=0.00,
  people=0).
seed: 20003000
bounds: [0.0, 0.0, 16.7727, 25.479]
robot:
  start: [8.0098, 22.8628, 1.7153]
  goal: [9.5525, 1.1082]
  step_limit: 1500
walls:
- start: [16.7727, 13.6946]
  end: [6.4341, 13.6946]
  thickness: 0.2
- start: [4.8992, 13.6946]
  end: [0.0, 13.6946]
  thickness: 0.2
obstacles:
- kind: machine
  shape: box
  position: [11.5577, 19.2645]
  yaw: -3.1416
  size: [1.7909, 1.5035]
- kind: shelving_unit
  shape: box
  position: [12.6094, 10.0704]
  yaw: -1.5708
  size: [3.056, 1.0991]
speed_zones:
- name: slow
  v_max: 0.59
  polygon:
  - [6.3426, 12.4516]
  - [2.3137, 12.4516]
  - [2.3137, 9.4356]
  - [6.3426, 9.4356]
people: []
