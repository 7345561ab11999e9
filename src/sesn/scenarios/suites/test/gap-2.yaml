name: test-gap-2
description: Procedural gap layout (width=13.27, length=21.62, gap=1.57, density=0.01,
  people=2).
seed: 30003002
bounds: [0.0, 0.0, 13.2735, 21.6205]
robot:
  start: [5.9474, 2.748, -0.3993]
  goal: [9.7509, 20.2588]
  step_limit: 1500
walls:
- start: [0.0, 11.3084]
  end: [0.7881, 11.3084]
  thickness: 0.2
- start: [2.3585, 11.3084]
  end: [13.2735, 11.3084]
  thickness: 0.2
obstacles:
- kind: machine
  shape: box
  position: [9.9161, 2.1202]
  yaw: 0.0
  size: [2.4039, 1.8246]
- kind: pillar
  shape: circle
  position: [4.8702, 14.9367]
  radius: 0.281
speed_zones:
- name: slow
  v_max: 0.52
  polygon:
  - [1.7587, 11.0444]
  - [8.4599, 11.0444]
  - [8.4599, 14.0871]
  - [1.7587, 14.0871]
people:
- route:
  - [2.3333, 6.1217]
  - [10.3072, 5.2716]
  speed: 0.745
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.3365, 7.5968]
  - [12.1665, 7.3238]
  speed: 0.562
  radius: 0.25
  behaviour: reactive
  loop: false
