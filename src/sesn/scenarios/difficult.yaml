name: difficult
description: 'Test map (Sec. 5.2): 25 x 40 m, 20 static obstacles (twice ''simple''),
  10 walking people, one of them (mid-map) oblivious to the robot.'
seed: 3
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [3.0, 1.5, 1.5708]
  goal: [22.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [4.4845, 20.3699]
  radius: 0.388
- kind: stacked_goods
  shape: box
  position: [11.5825, 36.7908]
  yaw: 0.8914
  size: [1.1821, 1.1252]
- kind: stacked_goods
  shape: box
  position: [14.9324, 20.7958]
  yaw: 1.5679
  size: [1.041, 0.862]
- kind: stacked_goods
  shape: box
  position: [6.2222, 9.9651]
  yaw: 1.4371
  size: [1.0628, 0.9539]
- kind: shelving_unit
  shape: box
  position: [5.6425, 36.3449]
  yaw: 1.5708
  size: [3.579, 0.8669]
- kind: stacked_goods
  shape: box
  position: [8.7397, 27.1639]
  yaw: 0.5666
  size: [1.5383, 1.4907]
- kind: shelving_unit
  shape: box
  position: [16.5562, 9.7483]
  yaw: 0.0
  size: [4.3722, 1.0181]
- kind: stationary_person
  shape: circle
  position: [17.3601, 20.8345]
  radius: 0.25
- kind: machine
  shape: box
  position: [15.0341, 35.2186]
  yaw: 0.0
  size: [1.7642, 1.792]
- kind: pillar
  shape: circle
  position: [8.978, 16.1185]
  radius: 0.3723
- kind: stationary_person
  shape: circle
  position: [18.034, 12.4952]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [18.6142, 30.8187]
  yaw: 0.0
  size: [4.52, 1.1866]
- kind: machine
  shape: box
  position: [15.3638, 17.3416]
  yaw: 0.0
  size: [2.2074, 1.926]
- kind: shelving_unit
  shape: box
  position: [19.9018, 2.482]
  yaw: 0.0
  size: [3.6933, 1.1922]
- kind: stacked_goods
  shape: box
  position: [3.3136, 6.3323]
  yaw: 0.1947
  size: [1.4278, 1.3712]
- kind: machine
  shape: box
  position: [20.9808, 18.8496]
  yaw: 1.5708
  size: [2.4936, 1.9979]
- kind: stacked_goods
  shape: box
  position: [8.9865, 8.9314]
  yaw: 0.7693
  size: [1.1225, 1.0005]
- kind: stationary_person
  shape: circle
  position: [16.0236, 6.014]
  radius: 0.25
- kind: machine
  shape: box
  position: [4.1116, 15.633]
  yaw: 0.0
  size: [1.7401, 1.7033]
- kind: pillar
  shape: circle
  position: [21.3198, 22.4575]
  radius: 0.3589
speed_zones:
- name: crossing
  v_max: 0.5
  polygon:
  - [6.0, 12.0]
  - [16.0, 12.0]
  - [16.0, 16.0]
  - [6.0, 16.0]
- name: assembly
  v_max: 0.5
  polygon:
  - [10.0, 26.0]
  - [19.0, 26.0]
  - [19.0, 30.0]
  - [10.0, 30.0]
people:
- route:
  - [4.3705, 7.6391]
  - [12.9072, 7.0665]
  - [22.1327, 6.3028]
  speed: 0.653
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.7553, 8.5609]
  - [9.2629, 6.8653]
  - [20.7006, 7.0312]
  speed: 0.689
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.1937, 12.2818]
  - [12.4504, 13.8324]
  - [23.9129, 12.9596]
  speed: 0.447
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.8401, 11.3315]
  - [9.7134, 22.0572]
  speed: 0.906
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0479, 19.2244]
  - [10.1376, 18.7467]
  - [23.0772, 21.1866]
  speed: 0.582
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.4064, 21.2003]
  - [13.9233, 23.2628]
  - [20.3043, 22.4394]
  speed: 0.737
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.6845, 25.9908]
  - [14.3514, 24.8771]
  - [21.449, 24.785]
  speed: 0.576
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.3579, 21.9405]
  - [14.5453, 33.4631]
  speed: 0.501
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.016, 30.5423]
  - [13.2864, 32.1674]
  - [23.4873, 32.1773]
  speed: 0.83
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3853, 31.6669]
  - [14.0389, 33.8624]
  - [20.9204, 33.8149]
  speed: 0.689
  radius: 0.25
  behaviour: reactive
  loop: false
