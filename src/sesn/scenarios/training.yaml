name: training
description: 'Training map (Sec. 5.1): 40 x 60 m, obstacle and people density rising
  from the lower-left start corner to the upper-right corner, 15 walking people.'
seed: 1
bounds: [0.0, 0.0, 40.0, 60.0]
robot:
  start: [2.0, 2.0, 0.7854]
  goal: [38.0, 58.0]
  step_limit: 1500
  goals:
  - [38.0, 58.0]
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [20.4729, 57.0278]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [16.9331, 49.6622]
  yaw: 1.1836
  size: [1.0165, 0.9226]
- kind: stacked_goods
  shape: box
  position: [13.1893, 47.3057]
  yaw: 0.3196
  size: [1.2419, 1.0586]
- kind: stationary_person
  shape: circle
  position: [30.0146, 16.8245]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [24.5201, 55.0379]
  yaw: 0.0979
  size: [1.2756, 1.1841]
- kind: pillar
  shape: circle
  position: [34.1053, 35.5765]
  radius: 0.3266
- kind: pillar
  shape: circle
  position: [27.3315, 47.2258]
  radius: 0.2787
- kind: shelving_unit
  shape: box
  position: [35.0615, 28.3146]
  yaw: 1.5708
  size: [4.4398, 1.1342]
- kind: shelving_unit
  shape: box
  position: [33.073, 53.1312]
  yaw: 1.5708
  size: [3.4233, 1.1325]
- kind: stacked_goods
  shape: box
  position: [2.5087, 49.5293]
  yaw: 1.0859
  size: [1.19, 0.9945]
- kind: stacked_goods
  shape: box
  position: [25.2854, 48.6165]
  yaw: 1.5647
  size: [1.1178, 0.9486]
- kind: pillar
  shape: circle
  position: [10.2747, 4.3914]
  radius: 0.2693
- kind: stacked_goods
  shape: box
  position: [29.0589, 21.9004]
  yaw: 0.3193
  size: [1.0658, 0.9132]
- kind: stacked_goods
  shape: box
  position: [27.5852, 30.0214]
  yaw: 0.2084
  size: [1.1277, 1.0163]
- kind: stacked_goods
  shape: box
  position: [4.9784, 44.0154]
  yaw: 0.6127
  size: [1.5047, 1.4971]
- kind: stacked_goods
  shape: box
  position: [25.0105, 41.6174]
  yaw: 1.478
  size: [1.2373, 1.0397]
- kind: machine
  shape: box
  position: [19.083, 7.6572]
  yaw: 1.5708
  size: [1.8878, 1.8333]
- kind: machine
  shape: box
  position: [24.2055, 51.676]
  yaw: 0.0
  size: [2.2828, 1.401]
- kind: pillar
  shape: circle
  position: [3.0084, 57.7719]
  radius: 0.3294
- kind: pillar
  shape: circle
  position: [6.1741, 30.6182]
  radius: 0.2914
- kind: pillar
  shape: circle
  position: [38.1661, 47.7928]
  radius: 0.3908
- kind: shelving_unit
  shape: box
  position: [3.7435, 35.9715]
  yaw: 1.5708
  size: [3.1954, 1.0964]
- kind: stacked_goods
  shape: box
  position: [26.0269, 36.3905]
  yaw: 0.2456
  size: [1.4111, 1.2377]
- kind: stationary_person
  shape: circle
  position: [24.8128, 15.0011]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [32.2179, 16.0315]
  radius: 0.269
- kind: stacked_goods
  shape: box
  position: [19.7602, 31.3332]
  yaw: 0.4364
  size: [1.4671, 1.4415]
- kind: stacked_goods
  shape: box
  position: [20.6062, 18.221]
  yaw: 0.9788
  size: [1.2258, 1.1028]
- kind: stacked_goods
  shape: box
  position: [26.576, 9.6374]
  yaw: 0.5987
  size: [1.3794, 1.2899]
- kind: stationary_person
  shape: circle
  position: [27.6518, 49.9821]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [19.0647, 38.3683]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [21.6695, 24.0686]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [6.8082, 36.8267]
  yaw: 1.5708
  size: [4.9834, 1.0906]
- kind: stacked_goods
  shape: box
  position: [12.3328, 30.8081]
  yaw: 0.248
  size: [1.32, 1.1289]
- kind: pillar
  shape: circle
  position: [30.5106, 42.5648]
  radius: 0.344
- kind: stacked_goods
  shape: box
  position: [36.1559, 5.858]
  yaw: 0.6586
  size: [1.535, 1.3093]
- kind: pillar
  shape: circle
  position: [37.1843, 52.4088]
  radius: 0.3132
- kind: pillar
  shape: circle
  position: [3.3602, 18.759]
  radius: 0.3039
- kind: pillar
  shape: circle
  position: [3.4875, 22.2265]
  radius: 0.354
- kind: stacked_goods
  shape: box
  position: [17.4489, 35.8817]
  yaw: 0.9533
  size: [1.1976, 1.1326]
- kind: pillar
  shape: circle
  position: [36.0778, 42.8965]
  radius: 0.3683
- kind: stationary_person
  shape: circle
  position: [20.0772, 13.5562]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [12.0139, 38.1393]
  yaw: 0.0
  size: [3.1419, 0.8298]
- kind: stacked_goods
  shape: box
  position: [19.3537, 47.2421]
  yaw: 1.437
  size: [1.5197, 1.4078]
- kind: shelving_unit
  shape: box
  position: [8.7342, 21.0818]
  yaw: 0.0
  size: [3.0701, 1.1081]
- kind: stacked_goods
  shape: box
  position: [8.6995, 29.834]
  yaw: 1.5685
  size: [1.4746, 1.32]
- kind: stacked_goods
  shape: box
  position: [11.559, 43.2007]
  yaw: 0.8545
  size: [1.2149, 1.1185]
- kind: stationary_person
  shape: circle
  position: [28.2051, 51.8161]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [33.0693, 48.0541]
  yaw: 0.6998
  size: [1.0663, 0.8765]
- kind: shelving_unit
  shape: box
  position: [21.7363, 37.475]
  yaw: 1.5708
  size: [4.5044, 0.8567]
- kind: stationary_person
  shape: circle
  position: [12.3025, 20.845]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [17.5328, 2.8362]
  yaw: 0.0
  size: [3.2508, 0.9885]
- kind: pillar
  shape: circle
  position: [34.3907, 18.3609]
  radius: 0.286
- kind: stacked_goods
  shape: box
  position: [9.2653, 57.3639]
  yaw: 0.8166
  size: [1.5905, 1.5657]
- kind: stacked_goods
  shape: box
  position: [31.2575, 7.1379]
  yaw: 0.7274
  size: [1.2004, 1.0757]
- kind: pillar
  shape: circle
  position: [26.2776, 21.8964]
  radius: 0.3742
- kind: pillar
  shape: circle
  position: [30.0772, 9.6892]
  radius: 0.2864
- kind: stationary_person
  shape: circle
  position: [15.4376, 53.1414]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [20.7653, 11.0097]
  radius: 0.3341
- kind: shelving_unit
  shape: box
  position: [32.1675, 39.2339]
  yaw: 0.0
  size: [3.2399, 0.8136]
- kind: stacked_goods
  shape: box
  position: [16.9472, 12.2459]
  yaw: 0.0643
  size: [1.3936, 1.2491]
- kind: pillar
  shape: circle
  position: [22.1866, 44.1845]
  radius: 0.2918
- kind: stationary_person
  shape: circle
  position: [9.3533, 54.2429]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [12.0673, 15.845]
  yaw: 1.389
  size: [1.1582, 1.1423]
- kind: stationary_person
  shape: circle
  position: [8.3744, 47.5577]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [15.2685, 37.1539]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [29.5827, 56.6335]
  yaw: 0.1445
  size: [1.1214, 0.9281]
- kind: stationary_person
  shape: circle
  position: [13.6901, 56.413]
  radius: 0.25
- kind: machine
  shape: box
  position: [4.2879, 28.1913]
  yaw: 0.0
  size: [2.3405, 1.5747]
- kind: shelving_unit
  shape: box
  position: [6.5158, 52.4027]
  yaw: 0.0
  size: [3.5374, 0.9532]
- kind: stacked_goods
  shape: box
  position: [13.5033, 26.2548]
  yaw: 1.1778
  size: [1.2112, 1.1581]
speed_zones:
- name: loading
  v_max: 0.5
  polygon:
  - [24.0, 40.0]
  - [34.0, 40.0]
  - [34.0, 46.0]
  - [24.0, 46.0]
- name: aisle
  v_max: 0.6
  polygon:
  - [12.0, 28.0]
  - [20.0, 28.0]
  - [20.0, 32.0]
  - [12.0, 32.0]
people:
- route:
  - [1.8351, 10.0281]
  - [6.5922, 14.5072]
  - [8.1896, 13.949]
  speed: 0.878
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.2737, 17.9823]
  - [20.7424, 22.6125]
  speed: 1.16
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.0571, 46.3648]
  - [22.7596, 45.7368]
  - [25.4193, 42.7714]
  speed: 0.38
  radius: 0.25
  behaviour: reactive
  loop: true
- route:
  - [38.3026, 5.5803]
  - [36.8537, 10.1802]
  - [33.7349, 16.4214]
  speed: 0.484
  radius: 0.25
  behaviour: reactive
  loop: true
- route:
  - [38.7344, 18.3835]
  - [35.1559, 18.0304]
  - [39.0, 20.362]
  - [36.6163, 21.1626]
  speed: 0.407
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [28.3029, 15.0097]
  - [27.2548, 24.2749]
  - [31.1252, 23.2735]
  - [23.5972, 24.596]
  speed: 0.403
  radius: 0.25
  behaviour: reactive
  loop: true
- route:
  - [29.0449, 39.0094]
  - [29.1793, 41.3419]
  - [28.2507, 40.9505]
  - [27.1148, 43.895]
  speed: 1.146
  radius: 0.25
  behaviour: reactive
  loop: true
- route:
  - [5.9231, 47.5419]
  - [8.792, 41.1594]
  - [10.9544, 46.9908]
  speed: 0.7
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [14.3104, 28.4076]
  - [18.2889, 27.6484]
  - [22.0052, 26.3103]
  - [15.556, 31.5536]
  speed: 0.85
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [26.6986, 34.0836]
  - [25.3545, 33.6048]
  - [24.653, 32.3149]
  speed: 0.888
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [28.9778, 46.6731]
  - [29.9238, 40.4488]
  speed: 1.141
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [27.5089, 53.2713]
  - [26.3746, 52.4383]
  speed: 0.807
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.4764, 31.0399]
  - [14.4067, 35.6798]
  speed: 0.334
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.8698, 28.5122]
  - [25.1714, 27.5059]
  speed: 0.679
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.2992, 54.3512]
  - [20.384, 55.4976]
  speed: 0.787
  radius: 0.25
  behaviour: reactive
  loop: false
