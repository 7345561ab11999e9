name: validation-paper-style-2
description: 'Paper-style map: 25 x 40 m, 15 static obstacles, 11 walking people (seed
  20900002).'
seed: 20900002
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [22.0, 1.5, 1.5708]
  goal: [3.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: machine
  shape: box
  position: [12.7168, 24.1731]
  yaw: 1.5708
  size: [2.3545, 1.881]
- kind: pillar
  shape: circle
  position: [14.1079, 5.2828]
  radius: 0.2654
- kind: stationary_person
  shape: circle
  position: [15.6861, 12.2039]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [10.5545, 3.1092]
  radius: 0.3877
- kind: pillar
  shape: circle
  position: [7.4651, 4.8417]
  radius: 0.3154
- kind: machine
  shape: box
  position: [14.0879, 14.6854]
  yaw: 0.0
  size: [1.5081, 1.2968]
- kind: machine
  shape: box
  position: [19.4588, 5.3839]
  yaw: 1.5708
  size: [2.2724, 1.5813]
- kind: machine
  shape: box
  position: [10.0655, 10.1549]
  yaw: 1.5708
  size: [1.663, 1.766]
- kind: stationary_person
  shape: circle
  position: [2.8366, 28.8757]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [17.9348, 28.3751]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [7.4602, 25.6601]
  radius: 0.3231
- kind: pillar
  shape: circle
  position: [20.8847, 9.3451]
  radius: 0.3959
- kind: pillar
  shape: circle
  position: [19.8926, 33.1394]
  radius: 0.3779
- kind: shelving_unit
  shape: box
  position: [18.7035, 12.4683]
  yaw: 1.5708
  size: [3.4254, 1.0252]
- kind: shelving_unit
  shape: box
  position: [9.2961, 20.124]
  yaw: 0.0
  size: [3.6373, 1.1273]
speed_zones: []
people:
- route:
  - [1.84, 6.6417]
  - [13.0186, 7.8154]
  - [22.708, 6.8444]
  speed: 0.58
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3453, 9.592]
  - [12.0955, 6.8938]
  - [21.6636, 8.1142]
  speed: 0.585
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0537, 9.5793]
  - [10.0235, 8.5238]
  - [22.5432, 10.8913]
  speed: 0.791
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.9102, 9.7382]
  - [6.249, 18.7145]
  speed: 0.97
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3364, 14.9998]
  - [11.1108, 18.6017]
  - [20.2686, 15.7734]
  speed: 0.762
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.8117, 16.9326]
  - [13.727, 17.332]
  - [21.6352, 19.5087]
  speed: 0.833
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.757, 22.2148]
  - [9.5969, 22.0893]
  - [21.9257, 22.5672]
  speed: 0.892
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.2381, 22.3561]
  - [17.3668, 31.6802]
  speed: 0.663
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.6884, 26.3382]
  - [12.0589, 26.5132]
  - [21.0097, 27.0121]
  speed: 0.772
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.5661, 29.7629]
  - [13.1669, 30.207]
  - [21.1673, 32.3258]
  speed: 0.444
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.3795, 35.5406]
  - [15.5539, 35.9094]
  - [22.2522, 33.28]
  speed: 0.736
  radius: 0.25
  behaviour: reactive
  loop: false
