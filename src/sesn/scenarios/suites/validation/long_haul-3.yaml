name: validation-long_haul-3
description: Procedural long_haul layout (width=19.60, length=71.84, density=0.01,
  people=6).
seed: 20005003
bounds: [0.0, 0.0, 19.6004, 71.84]
robot:
  start: [5.6858, 69.1726, -0.9159]
  goal: [2.4727, 2.315]
  step_limit: 2047
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [10.9123, 54.8141]
  yaw: -3.1416
  size: [3.776, 0.9114]
- kind: stationary_person
  shape: circle
  position: [10.4175, 42.1846]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [9.3734, 32.7937]
  yaw: -2.1556
  size: [1.3333, 1.2552]
- kind: pillar
  shape: circle
  position: [12.116, 20.4343]
  radius: 0.3983
- kind: stationary_person
  shape: circle
  position: [6.8093, 18.0296]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [7.5406, 59.2853]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [11.9817, 48.0188]
  yaw: -1.5708
  size: [3.5547, 1.1223]
- kind: machine
  shape: box
  position: [12.6858, 33.2396]
  yaw: -1.5708
  size: [2.4846, 1.2018]
- kind: stacked_goods
  shape: box
  position: [12.8351, 63.546]
  yaw: -1.5804
  size: [1.5819, 1.5757]
speed_zones: []
people:
- route:
  - [16.858, 52.9698]
  - [5.9817, 49.3293]
  - [2.1151, 49.9147]
  speed: 1.163
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.7901, 60.7617]
  - [16.3229, 56.5486]
  speed: 0.527
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.1401, 58.6631]
  - [7.4887, 54.4415]
  speed: 0.849
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.925, 14.7287]
  - [5.907, 15.3144]
  - [0.6, 15.1651]
  speed: 1.103
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.6968, 18.4875]
  - [7.807, 19.3207]
  - [1.3553, 17.8995]
  speed: 0.619
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.6435, 69.0424]
  - [10.7923, 69.4398]
  - [0.6982, 67.8021]
  speed: 0.571
  radius: 0.25
  behaviour: reactive
  loop: false
