name: test-doorways-1
description: Procedural doorways layout (width=16.93, length=38.07, walls=1, door=1.39,
  density=0.00, people=2).
seed: 30002001
bounds: [0.0, 0.0, 16.9273, 38.0702]
robot:
  start: [4.4573, 36.8448, 1.0197]
  goal: [9.3736, 2.5796]
  step_limit: 1500
walls:
- start: [16.9273, 19.5569]
  end: [3.7916, 19.5569]
  thickness: 0.2
- start: [2.3985, 19.5569]
  end: [0.0, 19.5569]
  thickness: 0.2
obstacles: []
speed_zones:
- name: slow
  v_max: 0.5
  polygon:
  - [7.5647, 11.0267]
  - [0.9914, 11.0267]
  - [0.9914, 6.3034]
  - [7.5647, 6.3034]
people:
- route:
  - [14.7559, 16.9166]
  - [2.8594, 16.9736]
  speed: 0.494
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.0583, 5.5382]
  - [1.3001, 4.9383]
  speed: 0.895
  radius: 0.25
  behaviour: reactive
  loop: false
