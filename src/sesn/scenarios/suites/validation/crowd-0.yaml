name: validation-crowd-0
description: Procedural crowd layout (width=23.50, length=34.36, density=0.00, people=22).
seed: 20006000
bounds: [0.0, 0.0, 34.356, 23.5048]
robot:
  start: [2.9969, 18.7968, -1.7159]
  goal: [31.9875, 11.3853]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [18.8222, 5.0645]
  radius: 0.25
speed_zones: []
people:
- route:
  - [17.4067, 2.3267]
  - [17.7792, 9.7764]
  - [18.0985, 22.0409]
  speed: 0.514
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.767, 9.0089]
  - [30.9097, 10.6006]
  speed: 1.102
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.7705, 12.7014]
  - [27.7218, 14.3296]
  speed: 1.175
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.1967, 4.1836]
  - [22.9763, 3.6444]
  speed: 0.912
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [31.0114, 1.1247]
  - [29.1388, 8.1889]
  - [30.4737, 21.3872]
  speed: 1.18
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.6, 1.7978]
  - [17.5285, 14.5921]
  - [17.4973, 21.423]
  speed: 1.094
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.4563, 18.1763]
  - [19.5508, 19.8512]
  speed: 0.595
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [33.4576, 2.2196]
  - [31.9455, 9.5209]
  - [31.2097, 20.887]
  speed: 1.075
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.4063, 1.6177]
  - [4.1964, 9.948]
  - [5.3729, 22.1627]
  speed: 0.983
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.2671, 1.1485]
  - [13.59, 8.9257]
  - [13.1587, 20.638]
  speed: 0.92
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [33.0555, 1.1291]
  - [32.3122, 7.7632]
  - [32.3277, 21.3269]
  speed: 1.128
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.4393, 2.8947]
  - [11.1573, 13.5534]
  - [8.2394, 21.6133]
  speed: 1.067
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.9638, 12.9244]
  - [12.2572, 14.8864]
  speed: 0.499
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.6059, 2.7126]
  - [20.954, 14.382]
  - [21.9973, 21.9294]
  speed: 1.137
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [17.7039, 0.777]
  - [18.1962, 12.0151]
  - [18.1691, 20.7456]
  speed: 1.103
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [15.376, 1.3451]
  - [16.3839, 11.0363]
  - [16.1949, 22.8317]
  speed: 0.912
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [12.1946, 17.1168]
  - [17.1842, 17.3014]
  speed: 0.782
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [10.7009, 1.5326]
  - [9.6192, 8.4272]
  - [9.3477, 22.3982]
  speed: 0.809
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.0446, 14.1218]
  - [29.4705, 14.812]
  speed: 0.925
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.7835, 1.4228]
  - [22.468, 8.8765]
  - [22.0078, 22.0484]
  speed: 0.605
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.4858, 1.4903]
  - [20.6221, 13.5024]
  - [23.2348, 22.7378]
  speed: 1.13
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [31.2419, 1.76]
  - [31.2551, 13.1354]
  - [32.4347, 22.2207]
  speed: 0.757
  radius: 0.25
  behaviour: reactive
  loop: false
