name: validation-paper-style-1
description: 'Paper-style map: 25 x 40 m, 10 static obstacles, 10 walking people (seed
  20900001).'
seed: 20900001
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [3.0, 1.5, 1.5708]
  goal: [22.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [13.2839, 13.5366]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [18.3288, 5.087]
  yaw: 0.0
  size: [3.3405, 0.9198]
- kind: shelving_unit
  shape: box
  position: [2.1741, 7.5849]
  yaw: 1.5708
  size: [4.3286, 1.106]
- kind: shelving_unit
  shape: box
  position: [12.689, 29.4259]
  yaw: 1.5708
  size: [4.9678, 1.0962]
- kind: machine
  shape: box
  position: [20.4828, 31.7703]
  yaw: 1.5708
  size: [1.965, 1.9476]
- kind: machine
  shape: box
  position: [10.8526, 20.9665]
  yaw: 1.5708
  size: [1.6763, 1.9562]
- kind: stationary_person
  shape: circle
  position: [22.5391, 3.7897]
  radius: 0.25
- kind: machine
  shape: box
  position: [11.6442, 7.427]
  yaw: 1.5708
  size: [2.4958, 1.4472]
- kind: machine
  shape: box
  position: [6.5802, 27.4653]
  yaw: 0.0
  size: [2.3031, 1.5593]
- kind: machine
  shape: box
  position: [3.1035, 26.1581]
  yaw: 1.5708
  size: [1.6397, 1.5097]
speed_zones: []
people:
- route:
  - [4.2119, 7.1914]
  - [11.2686, 5.4901]
  - [22.2618, 6.6304]
  speed: 0.593
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.7478, 8.2488]
  - [10.734, 9.4863]
  - [20.7741, 11.3526]
  speed: 0.886
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.6496, 11.9508]
  - [14.1803, 10.6359]
  - [23.3468, 11.4397]
  speed: 0.701
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.0739, 11.3461]
  - [3.7667, 21.1913]
  speed: 0.604
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.8702, 16.1065]
  - [11.6814, 15.6966]
  - [22.4418, 18.1562]
  speed: 0.896
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.8284, 22.6343]
  - [10.4002, 22.5847]
  - [21.9409, 20.3253]
  speed: 0.99
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.9895, 22.8948]
  - [10.6868, 23.0117]
  - [23.7567, 24.5747]
  speed: 0.466
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.1529, 25.0975]
  - [15.9679, 33.4549]
  speed: 0.438
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.065, 33.0314]
  - [9.085, 33.2184]
  - [22.6691, 33.197]
  speed: 0.988
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.2058, 32.8257]
  - [13.3832, 32.9132]
  - [21.2668, 33.397]
  speed: 0.696
  radius: 0.25
  behaviour: reactive
  loop: false
