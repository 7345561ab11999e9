name: validation-crowd-4
description: Procedural crowd layout (width=23.85, length=33.75, density=0.00, people=25).
seed: 20006004
bounds: [0.0, 0.0, 33.7462, 23.8529]
robot:
  start: [2.7429, 17.248, 2.3994]
  goal: [31.8677, 21.816]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [29.4596, 3.3294]
  yaw: 1.4091
  size: [1.1354, 0.9106]
- kind: shelving_unit
  shape: box
  position: [29.1419, 10.4302]
  yaw: 1.5708
  size: [4.805, 1.1401]
- kind: shelving_unit
  shape: box
  position: [23.3549, 19.0191]
  yaw: 0.0
  size: [3.7327, 0.9123]
- kind: machine
  shape: box
  position: [17.9469, 5.9145]
  yaw: 0.0
  size: [1.9159, 1.6076]
speed_zones:
- name: slow
  v_max: 0.57
  polygon:
  - [20.338, 6.3543]
  - [20.338, 13.7234]
  - [24.4806, 13.7234]
  - [24.4806, 6.3543]
people:
- route:
  - [6.4439, 0.6816]
  - [6.6798, 15.6086]
  - [8.7475, 22.1]
  speed: 0.473
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [12.8896, 1.4458]
  - [12.8572, 10.6073]
  - [15.2949, 21.2303]
  speed: 0.925
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.599, 15.4697]
  - [11.9528, 16.6203]
  speed: 1.07
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [28.061, 1.9164]
  - [27.9435, 14.2824]
  - [28.2213, 21.7366]
  speed: 0.511
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [30.4768, 1.2779]
  - [31.8103, 12.4493]
  - [32.0774, 22.6127]
  speed: 0.706
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.7435, 4.0968]
  - [14.0381, 2.8659]
  speed: 1.04
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [32.1235, 1.8884]
  - [31.0719, 7.8685]
  - [31.7342, 22.6976]
  speed: 0.617
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [26.3929, 1.2211]
  - [23.4945, 9.8714]
  - [26.9799, 21.1352]
  speed: 1.152
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.3545, 4.5559]
  - [23.2072, 3.5115]
  speed: 1.05
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.8268, 14.9134]
  - [27.3597, 16.6116]
  speed: 0.405
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [17.4822, 14.5492]
  - [25.4618, 15.017]
  speed: 0.662
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.2015, 1.6782]
  - [14.3714, 9.6972]
  - [16.9239, 21.6814]
  speed: 1.007
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [7.8716, 10.3095]
  - [13.6338, 8.8569]
  speed: 0.918
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.8614, 2.7051]
  - [21.1203, 16.4398]
  - [18.1295, 21.9941]
  speed: 0.843
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.0304, 8.7237]
  - [17.2437, 9.5443]
  speed: 0.608
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.0967, 2.9751]
  - [27.1357, 1.8148]
  speed: 1.042
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.378, 1.2433]
  - [5.5028, 14.1544]
  - [2.8132, 22.0608]
  speed: 0.439
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [15.2259, 0.6266]
  - [14.9268, 13.35]
  - [16.0863, 22.8909]
  speed: 1.06
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [26.3767, 0.7645]
  - [26.986, 10.0935]
  - [25.6101, 21.5626]
  speed: 1.067
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.1735, 0.8825]
  - [26.8206, 14.4423]
  - [26.2549, 21.2942]
  speed: 1.113
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.1528, 1.874]
  - [26.9186, 0.6]
  speed: 1.128
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.2291, 6.7263]
  - [32.4447, 6.1313]
  speed: 0.551
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [14.9661, 2.4462]
  - [15.8179, 9.1868]
  - [14.71, 21.2677]
  speed: 0.715
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.2881, 2.4736]
  - [10.8965, 11.4736]
  - [11.1107, 22.3625]
  speed: 0.757
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [26.7994, 2.3683]
  - [26.6743, 16.4628]
  - [30.0835, 22.4476]
  speed: 0.592
  radius: 0.25
  behaviour: reactive
  loop: false
