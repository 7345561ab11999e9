name: validation-doorways-1
description: Procedural doorways layout (width=14.01, length=39.90, walls=3, door=1.56,
  density=0.01, people=1).
seed: 20002001
bounds: [0.0, 0.0, 39.9009, 14.0131]
robot:
  start: [37.178, 10.1276, 0.366]
  goal: [2.7587, 4.4264]
  step_limit: 1500
walls:
- start: [28.9926, 14.0131]
  end: [28.9926, 9.5576]
  thickness: 0.2
- start: [28.9926, 8.0216]
  end: [28.9926, 6.8577]
  thickness: 0.2
- start: [28.9926, 5.2972]
  end: [28.9926, 0.0]
  thickness: 0.2
- start: [20.2586, 14.0131]
  end: [20.2586, 11.9786]
  thickness: 0.2
- start: [20.2586, 10.4181]
  end: [20.2586, 0.0]
  thickness: 0.2
- start: [10.3581, 14.0131]
  end: [10.3581, 4.6665]
  thickness: 0.2
- start: [10.3581, 3.106]
  end: [10.3581, 0.0]
  thickness: 0.2
obstacles:
- kind: pillar
  shape: circle
  position: [32.0097, 5.075]
  radius: 0.2885
- kind: stationary_person
  shape: circle
  position: [25.3985, 6.7083]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [15.8204, 4.319]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [7.0322, 8.0047]
  radius: 0.25
speed_zones: []
people:
- route:
  - [18.081, 12.0653]
  - [17.9613, 2.7407]
  speed: 0.718
  radius: 0.25
  behaviour: reactive
  loop: false
