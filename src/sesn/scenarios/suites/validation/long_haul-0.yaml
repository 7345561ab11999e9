name: validation-long_haul-0
description: Procedural long_haul layout (width=18.76, length=72.97, density=0.01,
  people=4).
seed: 20005000
bounds: [0.0, 0.0, 72.9712, 18.7591]
robot:
  start: [2.3082, 3.7643, 0.4897]
  goal: [70.6088, 8.956]
  step_limit: 2113
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [20.614, 7.2652]
  yaw: 0.0
  size: [4.8391, 1.023]
- kind: pillar
  shape: circle
  position: [3.03, 8.0785]
  radius: 0.2614
- kind: pillar
  shape: circle
  position: [53.0856, 8.6487]
  radius: 0.3389
- kind: stacked_goods
  shape: box
  position: [32.4859, 8.4852]
  yaw: -0.4219
  size: [1.0585, 0.9254]
- kind: stacked_goods
  shape: box
  position: [27.4137, 13.6614]
  yaw: -0.4188
  size: [1.5307, 1.3982]
- kind: stationary_person
  shape: circle
  position: [48.0424, 13.151]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [60.8087, 10.4481]
  radius: 0.3142
- kind: stationary_person
  shape: circle
  position: [1.8261, 6.7772]
  radius: 0.25
- kind: machine
  shape: box
  position: [43.0388, 9.3869]
  yaw: 0.0
  size: [2.1373, 1.412]
- kind: machine
  shape: box
  position: [31.1573, 3.4312]
  yaw: -1.5708
  size: [2.2574, 1.2603]
speed_zones: []
people:
- route:
  - [43.8508, 17.8577]
  - [44.1481, 12.9763]
  - [46.0311, 1.8964]
  speed: 1.031
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [52.1513, 6.9809]
  - [61.1464, 6.7477]
  speed: 1.045
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [62.1277, 18.0779]
  - [61.8867, 8.0505]
  - [58.7323, 0.6854]
  speed: 0.467
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [48.0017, 8.4074]
  - [52.0296, 6.6037]
  speed: 0.505
  radius: 0.25
  behaviour: reactive
  loop: false
