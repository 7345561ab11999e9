name: test-gap-1
description: Procedural gap layout (width=24.44, length=17.55, gap=1.43, density=0.00,
  people=6).
seed: 30003001
bounds: [0.0, 0.0, 17.5512, 24.4446]
robot:
  start: [2.8273, 5.9476, 1.6384]
  goal: [15.7448, 7.0784]
  step_limit: 1500
walls:
- start: [9.0648, 0.0]
  end: [9.0648, 14.1453]
  thickness: 0.2
- start: [9.0648, 15.574]
  end: [9.0648, 24.4446]
  thickness: 0.2
obstacles: []
speed_zones: []
people:
- route:
  - [1.6734, 0.6]
  - [1.5017, 22.8404]
  speed: 0.446
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.9496, 0.8229]
  - [12.0514, 23.0306]
  speed: 0.546
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [7.8411, 0.9621]
  - [7.7785, 22.815]
  speed: 1.045
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.368, 2.894]
  - [10.9068, 23.2032]
  speed: 0.707
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.1013, 2.7215]
  - [5.4893, 23.2661]
  speed: 0.535
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.815, 2.6822]
  - [11.297, 23.1527]
  speed: 1.12
  radius: 0.25
  behaviour: reactive
  loop: false
