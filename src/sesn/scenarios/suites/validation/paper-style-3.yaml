name: validation-paper-style-3
description: 'Paper-style map: 25 x 40 m, 23 static obstacles, 7 walking people (seed
  20900003).'
seed: 20900003
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [22.0, 1.5, 1.5708]
  goal: [3.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [16.9405, 32.5289]
  yaw: 1.5708
  size: [4.1495, 0.8232]
- kind: shelving_unit
  shape: box
  position: [14.8513, 5.0444]
  yaw: 0.0
  size: [4.4893, 1.1737]
- kind: pillar
  shape: circle
  position: [16.7898, 27.6927]
  radius: 0.2528
- kind: shelving_unit
  shape: box
  position: [4.236, 19.4816]
  yaw: 1.5708
  size: [3.175, 0.8716]
- kind: stacked_goods
  shape: box
  position: [22.1932, 27.3206]
  yaw: 1.0449
  size: [1.5928, 1.3721]
- kind: pillar
  shape: circle
  position: [9.7192, 4.7501]
  radius: 0.3864
- kind: shelving_unit
  shape: box
  position: [14.9887, 10.8296]
  yaw: 0.0
  size: [3.2073, 1.1096]
- kind: stacked_goods
  shape: box
  position: [6.3642, 7.7935]
  yaw: 0.5713
  size: [1.2613, 1.1728]
- kind: shelving_unit
  shape: box
  position: [9.5851, 32.4196]
  yaw: 1.5708
  size: [3.3576, 1.0982]
- kind: shelving_unit
  shape: box
  position: [10.2438, 21.9684]
  yaw: 0.0
  size: [3.0342, 0.8969]
- kind: shelving_unit
  shape: box
  position: [17.9509, 16.3211]
  yaw: 0.0
  size: [3.8033, 1.0551]
- kind: shelving_unit
  shape: box
  position: [2.4724, 27.1564]
  yaw: 1.5708
  size: [3.4237, 1.1889]
- kind: stacked_goods
  shape: box
  position: [7.9249, 28.8145]
  yaw: 0.797
  size: [1.0304, 1.0283]
- kind: stacked_goods
  shape: box
  position: [5.3334, 33.7391]
  yaw: 1.285
  size: [1.0221, 0.8817]
- kind: pillar
  shape: circle
  position: [14.5538, 14.1987]
  radius: 0.3233
- kind: stationary_person
  shape: circle
  position: [6.5229, 38.0733]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [21.6169, 33.9418]
  radius: 0.2732
- kind: stationary_person
  shape: circle
  position: [4.6359, 2.232]
  radius: 0.25
- kind: machine
  shape: box
  position: [17.188, 21.7284]
  yaw: 1.5708
  size: [2.133, 1.3104]
- kind: shelving_unit
  shape: box
  position: [22.9766, 20.3991]
  yaw: 1.5708
  size: [4.4465, 0.9877]
- kind: stationary_person
  shape: circle
  position: [9.3348, 9.6681]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [5.9211, 15.7976]
  yaw: 0.0
  size: [3.8916, 0.8041]
- kind: stationary_person
  shape: circle
  position: [14.5814, 30.4942]
  radius: 0.25
speed_zones: []
people:
- route:
  - [4.2776, 4.6102]
  - [15.4343, 6.9509]
  - [22.2371, 6.4292]
  speed: 0.688
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.8886, 10.6385]
  - [10.1167, 11.7885]
  - [20.7849, 11.9667]
  speed: 0.98
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.6087, 13.9779]
  - [12.7813, 12.503]
  - [22.3956, 12.5549]
  speed: 0.624
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.1813, 17.517]
  - [7.6587, 26.0768]
  speed: 0.772
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.1981, 24.2115]
  - [9.2183, 25.0715]
  - [21.6521, 24.229]
  speed: 0.515
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.9706, 31.195]
  - [12.2483, 28.8605]
  - [22.6702, 29.0742]
  speed: 0.429
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.4445, 34.2728]
  - [10.3504, 36.1023]
  - [22.2666, 36.738]
  speed: 0.645
  radius: 0.25
  behaviour: reactive
  loop: false
