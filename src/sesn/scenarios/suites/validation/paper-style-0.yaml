name: validation-paper-style-0
description: 'Paper-style map: 25 x 40 m, 24 static obstacles, 6 walking people (seed
  20900000).'
seed: 20900000
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [3.0, 1.5, 1.5708]
  goal: [22.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [2.609, 9.3566]
  radius: 0.2808
- kind: pillar
  shape: circle
  position: [9.4694, 6.4478]
  radius: 0.2762
- kind: pillar
  shape: circle
  position: [10.6934, 10.019]
  radius: 0.3377
- kind: stationary_person
  shape: circle
  position: [16.9005, 13.0441]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [14.0664, 27.9002]
  yaw: 0.5394
  size: [1.4118, 1.2023]
- kind: stationary_person
  shape: circle
  position: [14.98, 30.8821]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [14.9769, 8.8834]
  yaw: 0.5999
  size: [1.3067, 1.1713]
- kind: machine
  shape: box
  position: [16.4821, 34.4985]
  yaw: 0.0
  size: [2.2049, 1.8544]
- kind: machine
  shape: box
  position: [9.1385, 26.8202]
  yaw: 0.0
  size: [2.4482, 1.6262]
- kind: stacked_goods
  shape: box
  position: [19.9461, 4.2325]
  yaw: 0.5666
  size: [1.052, 0.9828]
- kind: pillar
  shape: circle
  position: [3.9472, 11.8799]
  radius: 0.3549
- kind: shelving_unit
  shape: box
  position: [8.8437, 14.9682]
  yaw: 0.0
  size: [4.4126, 1.0909]
- kind: shelving_unit
  shape: box
  position: [18.3246, 18.3245]
  yaw: 0.0
  size: [4.4222, 1.0789]
- kind: stacked_goods
  shape: box
  position: [6.9906, 33.8829]
  yaw: 1.0054
  size: [1.2668, 1.2218]
- kind: stacked_goods
  shape: box
  position: [7.2945, 22.7759]
  yaw: 1.0381
  size: [1.3491, 1.3392]
- kind: stationary_person
  shape: circle
  position: [8.4303, 3.1277]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [4.1917, 31.8363]
  yaw: 0.2037
  size: [1.2121, 1.0218]
- kind: stacked_goods
  shape: box
  position: [12.2734, 3.6917]
  yaw: 1.1941
  size: [1.4496, 1.4057]
- kind: stacked_goods
  shape: box
  position: [8.2386, 8.9196]
  yaw: 0.4952
  size: [1.5966, 1.5432]
- kind: machine
  shape: box
  position: [5.6606, 6.509]
  yaw: 1.5708
  size: [1.8937, 1.3055]
- kind: pillar
  shape: circle
  position: [17.6592, 3.2576]
  radius: 0.3977
- kind: stacked_goods
  shape: box
  position: [2.7926, 15.5028]
  yaw: 1.25
  size: [1.0741, 0.864]
- kind: pillar
  shape: circle
  position: [18.7938, 9.311]
  radius: 0.3843
- kind: machine
  shape: box
  position: [10.3085, 30.1199]
  yaw: 1.5708
  size: [1.9055, 1.9517]
speed_zones: []
people:
- route:
  - [4.866, 5.1251]
  - [10.4175, 5.1181]
  - [23.7486, 5.6221]
  speed: 0.479
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.5269, 13.4421]
  - [10.7612, 13.501]
  - [23.6017, 14.0838]
  speed: 0.506
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.1069, 17.9932]
  - [15.1128, 16.5299]
  - [23.81, 15.5904]
  speed: 0.809
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.0027, 20.6246]
  - [11.6458, 27.3353]
  speed: 0.513
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.5391, 25.6446]
  - [15.9634, 25.4675]
  - [23.9104, 25.8171]
  speed: 0.469
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.0692, 33.5335]
  - [12.4118, 31.421]
  - [21.1837, 32.6188]
  speed: 0.55
  radius: 0.25
  behaviour: reactive
  loop: false
