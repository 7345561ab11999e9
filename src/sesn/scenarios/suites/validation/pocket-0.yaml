name: validation-pocket-0
description: Procedural pocket layout (width=16.14, length=28.44, pocket_width=3.71,
  pocket_depth=5.75, dead_ends=1, people=4).
seed: 20004000
bounds: [0.0, 0.0, 28.4397, 16.1433]
robot:
  start: [25.5451, 8.3243, -2.4793]
  goal: [7.0216, 7.8591]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [12.271, 10.0462]
  yaw: -1.5708
  size: [1.0, 6.747]
- kind: shelving_unit
  shape: box
  position: [12.271, 5.3357]
  yaw: -1.5708
  size: [1.0, 6.747]
- kind: shelving_unit
  shape: box
  position: [9.3975, 7.6909]
  yaw: -1.5708
  size: [3.7104, 1.0]
speed_zones: []
people:
- route:
  - [6.4172, 14.4691]
  - [6.4172, 1.4402]
  speed: 0.969
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [5.8645, 14.9758]
  - [5.8645, 0.6654]
  speed: 0.655
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [6.9269, 13.2195]
  - [6.9269, 2.5539]
  speed: 0.627
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [27.2888, 14.4644]
  - [27.2888, 1.3166]
  speed: 0.566
  radius: 0.25
  behaviour: reactive
  loop: false
