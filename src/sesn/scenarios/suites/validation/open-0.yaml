name: validation-open-0
description: Procedural open layout (width=18.84, length=32.60, density=0.02, people=10).
seed: 20000000
bounds: [0.0, 0.0, 32.6006, 18.8356]
robot:
  start: [2.735, 6.2571, 0.5195]
  goal: [30.9122, 1.5418]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [14.0906, 4.7928]
  radius: 0.3015
- kind: pillar
  shape: circle
  position: [20.4156, 14.5606]
  radius: 0.265
- kind: machine
  shape: box
  position: [6.838, 11.8053]
  yaw: 0.0
  size: [1.9165, 1.9044]
- kind: shelving_unit
  shape: box
  position: [30.6197, 9.5067]
  yaw: 1.5708
  size: [4.2452, 0.8389]
- kind: shelving_unit
  shape: box
  position: [12.414, 8.817]
  yaw: 1.5708
  size: [3.5394, 0.8987]
- kind: stationary_person
  shape: circle
  position: [14.2911, 11.983]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [9.4911, 12.0154]
  radius: 0.25
- kind: machine
  shape: box
  position: [27.9679, 15.3082]
  yaw: 0.0
  size: [2.4522, 1.5492]
speed_zones: []
people:
- route:
  - [4.2067, 13.8308]
  - [8.8908, 15.374]
  speed: 1.041
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.453, 2.7629]
  - [4.5591, 11.3807]
  - [2.4917, 17.7808]
  speed: 0.821
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.5797, 2.2266]
  - [31.1681, 1.0467]
  speed: 0.574
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.4869, 0.6]
  - [18.6979, 6.4981]
  - [19.1913, 16.2435]
  speed: 1.173
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.9895, 1.9278]
  - [15.7451, 7.6217]
  - [17.4534, 16.914]
  speed: 0.407
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [7.1777, 6.3217]
  - [14.5672, 6.133]
  speed: 0.428
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.3034, 15.9468]
  - [25.6936, 16.6914]
  speed: 0.428
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.6, 2.4048]
  - [3.4513, 5.683]
  - [2.5866, 17.1007]
  speed: 0.842
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.9832, 1.168]
  - [9.0111, 0.6]
  speed: 0.518
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.5021, 13.2817]
  - [15.7097, 12.905]
  speed: 0.819
  radius: 0.25
  behaviour: reactive
  loop: false
