name: validation-gap-3
description: Procedural gap layout (width=18.34, length=26.69, gap=1.25, density=0.01,
  people=3).
seed: 20003003
bounds: [0.0, 0.0, 18.3437, 26.6931]
robot:
  start: [2.2127, 23.7718, -2.9012]
  goal: [11.7715, 2.3536]
  step_limit: 1500
walls:
- start: [18.3437, 14.0144]
  end: [15.6327, 14.0144]
  thickness: 0.2
- start: [14.3828, 14.0144]
  end: [0.0, 14.0144]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [9.1508, 21.1976]
  yaw: -2.7777
  size: [1.0724, 0.8697]
- kind: machine
  shape: box
  position: [14.0756, 19.4749]
  yaw: -3.1416
  size: [1.6032, 1.4585]
- kind: machine
  shape: box
  position: [6.7151, 9.8315]
  yaw: -1.5708
  size: [2.212, 1.815]
speed_zones: []
people:
- route:
  - [16.6468, 2.9256]
  - [1.8537, 2.3511]
  speed: 0.987
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.8469, 18.0367]
  - [2.5072, 17.0536]
  speed: 0.777
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.7437, 5.916]
  - [2.4602, 6.7582]
  speed: 0.627
  radius: 0.25
  behaviour: reactive
  loop: false
