name: validation-long_haul-1
description: Procedural long_haul layout (width=11.38, length=69.33, density=0.01,
  people=3).
seed: 20005001
bounds: [0.0, 0.0, 11.3849, 69.3341]
robot:
  start: [9.6167, 67.0257, 1.139]
  goal: [4.2146, 1.5831]
  step_limit: 2030
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [9.7847, 32.2412]
  radius: 0.2929
- kind: stationary_person
  shape: circle
  position: [9.4605, 37.3529]
  radius: 0.25
- kind: machine
  shape: box
  position: [8.845, 10.0062]
  yaw: -1.5708
  size: [1.6102, 1.5628]
- kind: stacked_goods
  shape: box
  position: [2.559, 32.4688]
  yaw: -0.1475
  size: [1.5858, 1.5083]
- kind: stationary_person
  shape: circle
  position: [8.7929, 5.2599]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [7.6223, 43.8888]
  radius: 0.25
speed_zones: []
people:
- route:
  - [2.124, 25.323]
  - [6.4901, 26.6634]
  - [9.8065, 25.4757]
  speed: 0.464
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.4668, 10.2218]
  - [4.6758, 1.7331]
  speed: 1.092
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [5.6812, 31.4338]
  - [5.3252, 22.2306]
  speed: 0.666
  radius: 0.25
  behaviour: reactive
  loop: false
