name: validation-doorways-0
description: Procedural doorways layout (width=18.40, length=43.78, walls=3, door=1.08,
  density=0.01, people=5).
seed: 20002000
bounds: [0.0, 0.0, 18.4031, 43.7796]
robot:
  start: [9.1845, 1.9175, -0.7073]
  goal: [8.5454, 41.4211]
  step_limit: 1500
walls:
- start: [18.4031, 11.2848]
  end: [10.5738, 11.2848]
  thickness: 0.2
- start: [9.4955, 11.2848]
  end: [0.0, 11.2848]
  thickness: 0.2
- start: [18.4031, 20.7791]
  end: [8.8206, 20.7791]
  thickness: 0.2
- start: [7.7423, 20.7791]
  end: [0.0, 20.7791]
  thickness: 0.2
- start: [18.4031, 34.0746]
  end: [9.1602, 34.0746]
  thickness: 0.2
- start: [8.0818, 34.0746]
  end: [0.0, 34.0746]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [5.4895, 8.5588]
  yaw: 2.9814
  size: [1.0464, 0.9222]
- kind: stacked_goods
  shape: box
  position: [8.3236, 6.3601]
  yaw: 2.9997
  size: [1.4425, 1.2589]
- kind: stacked_goods
  shape: box
  position: [5.3259, 15.6957]
  yaw: 3.1217
  size: [1.4823, 1.3233]
- kind: stationary_person
  shape: circle
  position: [10.8184, 23.3506]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [7.7141, 24.8039]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [6.9189, 38.5971]
  yaw: 1.5708
  size: [3.1375, 0.9755]
- kind: shelving_unit
  shape: box
  position: [13.3625, 40.5815]
  yaw: 3.1416
  size: [4.3015, 0.9149]
speed_zones: []
people:
- route:
  - [16.2869, 29.2993]
  - [1.9878, 29.296]
  speed: 0.94
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.1121, 29.8515]
  - [0.8838, 30.5603]
  speed: 0.991
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [16.1132, 21.8175]
  - [0.7826, 22.2416]
  speed: 0.559
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.8197, 13.9718]
  - [1.2692, 13.2354]
  speed: 0.654
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [17.5024, 5.6106]
  - [1.7143, 4.7122]
  speed: 0.452
  radius: 0.25
  behaviour: oblivious
  loop: false
