name: test-gap-4
description: Procedural gap layout (width=16.38, length=30.00, gap=1.28, density=0.01,
  people=5).
seed: 30003004
bounds: [0.0, 0.0, 16.3833, 29.9969]
robot:
  start: [4.3152, 2.2185, -0.6759]
  goal: [11.4208, 28.1861]
  step_limit: 1500
walls:
- start: [0.0, 14.734]
  end: [8.1312, 14.734]
  thickness: 0.2
- start: [9.4134, 14.734]
  end: [16.3833, 14.734]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [8.364, 3.4629]
  yaw: 1.4505
  size: [1.3669, 1.2276]
- kind: stacked_goods
  shape: box
  position: [12.507, 2.1138]
  yaw: 0.0532
  size: [1.2038, 1.0983]
- kind: shelving_unit
  shape: box
  position: [4.0603, 23.7427]
  yaw: 0.0
  size: [3.8192, 1.0373]
speed_zones:
- name: slow
  v_max: 0.56
  polygon:
  - [1.6223, 19.8815]
  - [9.1858, 19.8815]
  - [9.1858, 25.7514]
  - [1.6223, 25.7514]
people:
- route:
  - [1.1033, 12.9195]
  - [13.949, 13.908]
  speed: 0.919
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.6549, 5.8509]
  - [13.9844, 5.2629]
  speed: 0.924
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.7971, 27.0172]
  - [14.0354, 26.8034]
  speed: 0.638
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.7962, 16.0855]
  - [13.7853, 16.7088]
  speed: 0.938
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.8567, 16.6465]
  - [13.9202, 16.6557]
  speed: 1.072
  radius: 0.25
  behaviour: reactive
  loop: false
