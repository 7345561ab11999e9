name: test-crowd-1
description: Procedural crowd layout (width=22.91, length=25.28, density=0.00, people=12).
seed: 30006001
bounds: [0.0, 0.0, 22.9135, 25.2846]
robot:
  start: [14.0536, 2.4284, -0.6629]
  goal: [18.5556, 23.7398]
  step_limit: 1500
walls: []
obstacles:
- kind: machine
  shape: box
  position: [7.6387, 12.2411]
  yaw: 0.0
  size: [1.9057, 1.3908]
- kind: stacked_goods
  shape: box
  position: [17.717, 12.8799]
  yaw: 0.4936
  size: [1.5456, 1.2648]
speed_zones: []
people:
- route:
  - [0.654, 2.1041]
  - [15.1793, 2.8198]
  - [21.4918, 0.6703]
  speed: 0.68
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [13.4525, 6.1111]
  - [11.6213, 15.4415]
  speed: 0.711
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.2162, 8.8749]
  - [11.4111, 17.3349]
  speed: 0.757
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.8496, 10.6062]
  - [4.7243, 14.6802]
  speed: 0.513
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.5745, 18.2861]
  - [9.5086, 15.6431]
  - [20.8934, 16.2545]
  speed: 0.852
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.8816, 4.3806]
  - [20.2468, 9.7361]
  speed: 1.076
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.0872, 15.5525]
  - [11.7863, 21.8142]
  speed: 0.653
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.5941, 2.3171]
  - [13.3375, 1.2829]
  - [20.476, 1.7634]
  speed: 0.936
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [10.4464, 7.1022]
  - [12.2169, 15.2481]
  speed: 0.639
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.8622, 13.9883]
  - [0.6, 19.1846]
  speed: 0.469
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.8549, 15.882]
  - [13.8004, 17.5815]
  - [20.9749, 16.2425]
  speed: 0.851
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [16.4989, 2.9974]
  - [15.1437, 11.6657]
  speed: 0.487
  radius: 0.25
  behaviour: reactive
  loop: false
