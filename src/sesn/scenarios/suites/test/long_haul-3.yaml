name: test-long_haul-3
description: Procedural long_haul layout (width=19.85, length=67.01, density=0.01,
  people=3).
seed: 30005003
bounds: [0.0, 0.0, 67.0091, 19.8489]
robot:
  start: [64.7775, 15.5985, 2.5047]
  goal: [1.5, 8.7875]
  step_limit: 1984
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [53.0035, 11.4623]
  yaw: -2.623
  size: [1.25, 1.0464]
- kind: shelving_unit
  shape: box
  position: [9.7963, 14.5037]
  yaw: -1.5708
  size: [4.8507, 0.939]
- kind: stacked_goods
  shape: box
  position: [19.4214, 5.4797]
  yaw: -2.922
  size: [1.2966, 1.0799]
- kind: machine
  shape: box
  position: [33.7224, 11.8007]
  yaw: -1.5708
  size: [1.7601, 1.3682]
- kind: stacked_goods
  shape: box
  position: [30.5647, 5.1956]
  yaw: -2.0357
  size: [1.4042, 1.1486]
- kind: stationary_person
  shape: circle
  position: [7.2397, 4.6588]
  radius: 0.25
- kind: machine
  shape: box
  position: [21.9448, 8.1458]
  yaw: -1.5708
  size: [1.8374, 1.861]
- kind: machine
  shape: box
  position: [42.259, 10.0489]
  yaw: 3.1416
  size: [2.3631, 1.7229]
- kind: pillar
  shape: circle
  position: [63.7003, 9.9407]
  radius: 0.3671
- kind: stationary_person
  shape: circle
  position: [9.4894, 9.3911]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [45.6392, 11.6181]
  radius: 0.2973
- kind: shelving_unit
  shape: box
  position: [24.5475, 14.7405]
  yaw: 3.1416
  size: [4.5723, 1.0577]
speed_zones: []
people:
- route:
  - [32.0515, 18.0692]
  - [31.9, 9.3874]
  - [33.2027, 1.1188]
  speed: 0.498
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [36.1458, 17.2212]
  - [37.6432, 9.4783]
  - [37.3563, 1.8184]
  speed: 0.445
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.5961, 1.0161]
  - [18.2305, 0.6]
  speed: 1.194
  radius: 0.25
  behaviour: reactive
  loop: false
