name: test-doorways-0
description: Procedural doorways layout (width=21.54, length=31.81, walls=3, door=1.36,
  density=0.01, people=8).
seed: 30002000
bounds: [0.0, 0.0, 31.8145, 21.5351]
robot:
  start: [2.0863, 6.5734, 0.9255]
  goal: [30.4399, 2.5296]
  step_limit: 1500
walls:
- start: [6.9523, 0.0]
  end: [6.9523, 3.5234]
  thickness: 0.2
- start: [6.9523, 4.888]
  end: [6.9523, 8.4861]
  thickness: 0.2
- start: [6.9523, 9.6979]
  end: [6.9523, 21.5351]
  thickness: 0.2
- start: [15.984, 0.0]
  end: [15.984, 12.3489]
  thickness: 0.2
- start: [15.984, 13.4375]
  end: [15.984, 16.7263]
  thickness: 0.2
- start: [15.984, 18.0909]
  end: [15.984, 21.5351]
  thickness: 0.2
- start: [24.0184, 0.0]
  end: [24.0184, 17.7877]
  thickness: 0.2
- start: [24.0184, 19.1523]
  end: [24.0184, 21.5351]
  thickness: 0.2
obstacles:
- kind: machine
  shape: box
  position: [3.1387, 10.9466]
  yaw: 1.5708
  size: [2.1425, 1.9114]
- kind: stacked_goods
  shape: box
  position: [10.3803, 5.8239]
  yaw: 1.3399
  size: [1.2415, 1.07]
- kind: stationary_person
  shape: circle
  position: [21.6809, 10.1305]
  radius: 0.25
- kind: stacked_goods
  shape: box
  position: [27.8827, 6.9015]
  yaw: 0.0903
  size: [1.2846, 1.1183]
speed_zones: []
people:
- route:
  - [5.2294, 2.576]
  - [5.8878, 18.903]
  speed: 0.805
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.0507, 2.6478]
  - [8.4299, 19.4546]
  speed: 0.71
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.8817, 0.7455]
  - [18.0278, 19.7904]
  speed: 0.88
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.6993, 0.8404]
  - [19.2886, 18.8998]
  speed: 0.865
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.2808, 2.0864]
  - [18.7247, 19.4852]
  speed: 1.088
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.5652, 1.9411]
  - [24.9591, 19.3346]
  speed: 0.791
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.61, 0.9007]
  - [5.9555, 18.5538]
  speed: 0.467
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.2085, 2.1714]
  - [5.254, 20.3646]
  speed: 0.819
  radius: 0.25
  behaviour: oblivious
  loop: false
