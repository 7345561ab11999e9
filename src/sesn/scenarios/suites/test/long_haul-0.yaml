name: test-long_haul-0
description: Procedural long_haul layout (width=17.08, length=66.52, density=0.01,
  people=0).
seed: 30005000
bounds: [0.0, 0.0, 66.5197, 17.0791]
robot:
  start: [64.4126, 6.3077, -1.4892]
  goal: [2.2131, 14.9523]
  step_limit: 1973
walls: []
obstacles:
- kind: machine
  shape: box
  position: [38.3357, 8.4565]
  yaw: 3.1416
  size: [2.4485, 1.6828]
- kind: machine
  shape: box
  position: [53.858, 8.7913]
  yaw: 3.1416
  size: [2.0331, 1.3889]
- kind: stacked_goods
  shape: box
  position: [21.6306, 9.8826]
  yaw: -2.7365
  size: [1.3152, 1.269]
- kind: machine
  shape: box
  position: [9.7517, 7.312]
  yaw: 3.1416
  size: [2.4384, 1.7227]
- kind: stationary_person
  shape: circle
  position: [61.0349, 1.4956]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [12.2292, 2.1226]
  yaw: 3.1416
  size: [3.4911, 0.9643]
- kind: stationary_person
  shape: circle
  position: [59.9329, 4.2035]
  radius: 0.25
speed_zones:
- name: slow
  v_max: 0.49
  polygon:
  - [14.8552, 10.1759]
  - [14.8552, 5.2267]
  - [9.5379, 5.2267]
  - [9.5379, 10.1759]
people: []
