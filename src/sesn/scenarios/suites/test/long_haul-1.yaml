name: test-long_haul-1
description: Procedural long_haul layout (width=14.44, length=78.21, density=0.00,
  people=8).
seed: 30005001
bounds: [0.0, 0.0, 78.2113, 14.4441]
robot:
  start: [75.24, 8.6493, 0.3333]
  goal: [1.5422, 8.2304]
  step_limit: 2220
walls: []
obstacles:
- kind: machine
  shape: box
  position: [75.274, 2.9735]
  yaw: -1.5708
  size: [1.9558, 1.5747]
- kind: machine
  shape: box
  position: [15.0987, 7.5194]
  yaw: 3.1416
  size: [2.3197, 1.6245]
- kind: machine
  shape: box
  position: [41.5735, 5.2962]
  yaw: 3.1416
  size: [2.1678, 1.6867]
- kind: stationary_person
  shape: circle
  position: [60.4494, 5.9275]
  radius: 0.25
speed_zones:
- name: slow
  v_max: 0.56
  polygon:
  - [63.6018, 11.1923]
  - [63.6018, 6.4948]
  - [58.1486, 6.4948]
  - [58.1486, 11.1923]
people:
- route:
  - [62.257, 13.7151]
  - [62.5361, 4.5204]
  - [60.2182, 2.7301]
  speed: 0.781
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [48.1585, 13.8441]
  - [49.0534, 5.3593]
  - [46.0899, 0.9593]
  speed: 0.687
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [67.3288, 2.7854]
  - [57.4313, 1.7898]
  speed: 1.022
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [57.0248, 13.6444]
  - [56.8014, 9.8449]
  - [57.5295, 0.9769]
  speed: 0.738
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [9.9667, 5.3398]
  - [4.7822, 5.5959]
  speed: 0.7
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [34.3503, 5.8746]
  - [29.7107, 4.4896]
  speed: 0.889
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [28.0189, 11.7237]
  - [27.4369, 6.8259]
  - [27.3723, 1.755]
  speed: 1.06
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [71.3687, 2.5515]
  - [66.9675, 2.6531]
  speed: 1.014
  radius: 0.25
  behaviour: reactive
  loop: false
