name: validation-doorways-4
description: Procedural doorways layout (width=14.42, length=38.68, walls=3, door=1.20,
  density=0.00, people=6).
seed: 20002004
bounds: [0.0, 0.0, 38.684, 14.4195]
robot:
  start: [1.0984, 5.0239, 2.7617]
  goal: [35.7658, 5.2438]
  step_limit: 1500
walls:
- start: [10.7998, 0.0]
  end: [10.7998, 0.7426]
  thickness: 0.2
- start: [10.7998, 1.9432]
  end: [10.7998, 14.4195]
  thickness: 0.2
- start: [19.9078, 0.0]
  end: [19.9078, 8.7339]
  thickness: 0.2
- start: [19.9078, 9.9345]
  end: [19.9078, 14.4195]
  thickness: 0.2
- start: [29.7223, 0.0]
  end: [29.7223, 9.6557]
  thickness: 0.2
- start: [29.7223, 10.8563]
  end: [29.7223, 14.4195]
  thickness: 0.2
obstacles: []
speed_zones:
- name: slow
  v_max: 0.58
  polygon:
  - [4.1545, 2.5483]
  - [4.1545, 7.1988]
  - [10.0795, 7.1988]
  - [10.0795, 2.5483]
people:
- route:
  - [36.2825, 2.8246]
  - [36.742, 11.5447]
  speed: 0.915
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [36.3278, 1.5835]
  - [37.2147, 12.2529]
  speed: 1.184
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [36.1467, 2.2809]
  - [36.2845, 12.2839]
  speed: 0.804
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.2586, 2.7652]
  - [23.6672, 13.3754]
  speed: 1.119
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.1331, 2.7379]
  - [23.2269, 12.51]
  speed: 0.786
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [25.5096, 0.9078]
  - [24.8552, 13.8195]
  speed: 0.542
  radius: 0.25
  behaviour: reactive
  loop: false
