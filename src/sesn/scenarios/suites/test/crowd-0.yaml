name: test-crowd-0
description: Procedural crowd layout (width=24.55, length=30.32, density=0.00, people=15).
seed: 30006000
bounds: [0.0, 0.0, 24.5504, 30.3155]
robot:
  start: [14.4176, 27.9961, -0.2348]
  goal: [12.9044, 2.973]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [11.8873, 21.3637]
  yaw: -3.0401
  size: [1.3566, 1.1303]
- kind: stacked_goods
  shape: box
  position: [2.8735, 15.2065]
  yaw: -1.574
  size: [1.0136, 0.8627]
speed_zones:
- name: slow
  v_max: 0.54
  polygon:
  - [18.5809, 5.6005]
  - [11.017, 5.6005]
  - [11.017, 1.0793]
  - [18.5809, 1.0793]
people:
- route:
  - [23.8812, 19.0934]
  - [10.3215, 18.3001]
  - [1.0748, 19.1668]
  speed: 0.407
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.4178, 12.3043]
  - [12.8561, 10.3868]
  - [2.3572, 10.0369]
  speed: 0.689
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.2411, 11.4815]
  - [16.6799, 14.3467]
  - [2.1985, 13.7272]
  speed: 1.149
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [10.8146, 12.8047]
  - [12.5092, 4.5863]
  speed: 0.924
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.4603, 11.02]
  - [9.8412, 10.5598]
  - [2.6632, 12.594]
  speed: 0.717
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.5086, 9.579]
  - [17.1734, 8.7646]
  - [2.7862, 12.2784]
  speed: 0.706
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.7654, 12.2988]
  - [12.2935, 13.2805]
  - [2.3986, 13.8107]
  speed: 1.186
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.7835, 5.4298]
  - [10.7305, 5.6958]
  - [2.8324, 6.2877]
  speed: 0.741
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.4502, 3.4921]
  - [14.1661, 3.7348]
  - [0.6, 4.8576]
  speed: 1.155
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [23.8671, 6.283]
  - [11.9261, 8.1119]
  - [1.0234, 5.4069]
  speed: 0.97
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.9025, 16.7347]
  - [20.842, 7.0801]
  speed: 1.091
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [20.5661, 28.1035]
  - [22.4419, 19.3943]
  speed: 0.44
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.4271, 15.9637]
  - [12.2554, 15.9934]
  - [2.8715, 13.7404]
  speed: 0.808
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.1259, 19.705]
  - [4.9287, 10.7409]
  speed: 0.506
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [12.3853, 9.1416]
  - [12.0181, 4.9858]
  speed: 0.814
  radius: 0.25
  behaviour: reactive
  loop: false
