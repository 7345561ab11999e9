name: test-long_haul-2
description: Procedural long_haul layout (width=18.95, length=78.23, density=0.01,
  people=2).
seed: 30005002
bounds: [0.0, 0.0, 78.2255, 18.9477]
robot:
  start: [1.9969, 2.1459, -1.6716]
  goal: [76.529, 9.0455]
  step_limit: 2324
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [62.4015, 10.052]
  yaw: 0.1735
  size: [1.4579, 1.2205]
- kind: machine
  shape: box
  position: [72.0578, 11.031]
  yaw: 0.0
  size: [1.9229, 1.3738]
- kind: shelving_unit
  shape: box
  position: [27.3785, 10.0184]
  yaw: 0.0
  size: [3.7887, 0.9728]
- kind: shelving_unit
  shape: box
  position: [66.3607, 11.6267]
  yaw: 1.5708
  size: [3.2297, 0.849]
- kind: stationary_person
  shape: circle
  position: [73.8206, 13.9767]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [73.7521, 16.7973]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [51.3502, 5.9123]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [51.3326, 10.4031]
  yaw: 0.9608
  size: [1.2211, 0.9846]
- kind: shelving_unit
  shape: box
  position: [6.0391, 7.9193]
  yaw: 0.0
  size: [4.9333, 1.0729]
- kind: shelving_unit
  shape: box
  position: [58.2825, 7.0163]
  yaw: 0.0
  size: [4.6031, 1.1541]
- kind: stationary_person
  shape: circle
  position: [21.2126, 3.7681]
  radius: 0.25
speed_zones: []
people:
- route:
  - [48.462, 2.5076]
  - [47.4669, 7.3062]
  - [50.2152, 18.0494]
  speed: 0.575
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [30.1915, 1.0207]
  - [30.0896, 9.512]
  - [28.0063, 18.2851]
  speed: 0.595
  radius: 0.25
  behaviour: reactive
  loop: false
