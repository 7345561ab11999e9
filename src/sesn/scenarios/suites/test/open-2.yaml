name: test-open-2
description: Procedural open layout (width=26.78, length=34.14, density=0.02, people=3).
seed: 30000002
bounds: [0.0, 0.0, 26.7783, 34.1384]
robot:
  start: [10.1838, 2.5872, -1.3956]
  goal: [6.2202, 31.2674]
  step_limit: 1500
walls: []
obstacles:
- kind: machine
  shape: box
  position: [12.4107, 31.2406]
  yaw: 3.1416
  size: [1.6138, 1.243]
- kind: shelving_unit
  shape: box
  position: [16.4114, 8.0764]
  yaw: 3.1416
  size: [3.3948, 0.852]
- kind: machine
  shape: box
  position: [22.3268, 21.9496]
  yaw: 1.5708
  size: [2.4612, 1.7931]
- kind: stationary_person
  shape: circle
  position: [1.738, 11.9796]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [10.2404, 12.4375]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [18.1501, 28.2027]
  yaw: 2.2706
  size: [1.0093, 0.8346]
- kind: machine
  shape: box
  position: [23.6296, 5.39]
  yaw: 1.5708
  size: [2.0378, 1.4932]
- kind: pillar
  shape: circle
  position: [25.0952, 1.461]
  radius: 0.2595
- kind: machine
  shape: box
  position: [15.7697, 24.9726]
  yaw: 1.5708
  size: [1.9269, 1.6125]
- kind: shelving_unit
  shape: box
  position: [18.5408, 12.8603]
  yaw: 1.5708
  size: [4.5141, 1.1909]
- kind: machine
  shape: box
  position: [13.8297, 11.757]
  yaw: 1.5708
  size: [2.1257, 1.5798]
- kind: stationary_person
  shape: circle
  position: [12.7878, 26.6865]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [18.4782, 31.9243]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [24.46, 8.7028]
  radius: 0.3716
- kind: stationary_person
  shape: circle
  position: [6.3113, 4.5663]
  radius: 0.25
speed_zones: []
people:
- route:
  - [25.5562, 16.5692]
  - [24.8556, 22.0473]
  speed: 0.888
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3647, 12.2733]
  - [3.5573, 19.2285]
  speed: 0.56
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.4152, 7.0894]
  - [11.7245, 13.1047]
  speed: 0.73
  radius: 0.25
  behaviour: reactive
  loop: false
