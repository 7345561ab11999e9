name: validation-crowd-2
description: Procedural crowd layout (width=18.96, length=25.26, density=0.00, people=24).
seed: 20006002
bounds: [0.0, 0.0, 18.9646, 25.2631]
robot:
  start: [11.5593, 1.5919, 2.0182]
  goal: [5.2505, 23.4292]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [2.533, 10.7937]
  yaw: 0.4931
  size: [1.3663, 1.3282]
- kind: machine
  shape: box
  position: [2.4029, 5.6571]
  yaw: 1.5708
  size: [1.8679, 1.8234]
speed_zones:
- name: slow
  v_max: 0.46
  polygon:
  - [9.6043, 8.228]
  - [15.5448, 8.228]
  - [15.5448, 12.0682]
  - [9.6043, 12.0682]
people:
- route:
  - [2.5525, 8.9668]
  - [6.7099, 7.2662]
  - [17.1321, 7.8027]
  speed: 1.011
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.5362, 11.8487]
  - [18.0784, 20.5204]
  speed: 1.136
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [0.76, 15.8222]
  - [6.0787, 14.3904]
  - [16.4085, 16.2]
  speed: 0.415
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.7717, 9.7598]
  - [17.5644, 17.1126]
  speed: 0.919
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.6, 17.5317]
  - [8.4661, 18.2638]
  - [16.6966, 16.7355]
  speed: 0.704
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0564, 8.3896]
  - [8.1845, 8.185]
  - [16.6733, 7.274]
  speed: 0.545
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.1157, 13.6535]
  - [4.6709, 20.9432]
  speed: 0.549
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [2.9731, 7.03]
  - [13.1156, 6.4691]
  - [16.4759, 5.3435]
  speed: 0.581
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.095, 9.3803]
  - [9.9797, 6.6866]
  - [18.2354, 7.0216]
  speed: 0.535
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.1902, 12.5816]
  - [16.4316, 22.2618]
  speed: 0.614
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.2289, 17.1156]
  - [15.9762, 23.6354]
  speed: 0.925
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.4849, 8.0024]
  - [8.9077, 13.7421]
  speed: 0.591
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.9227, 17.0797]
  - [12.1447, 18.6737]
  - [17.9835, 17.2769]
  speed: 0.997
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.1738, 19.0695]
  - [11.706, 19.6067]
  - [17.2034, 18.685]
  speed: 0.948
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.3627, 12.3563]
  - [17.2648, 21.2771]
  speed: 0.97
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.1704, 16.9829]
  - [8.0455, 14.6139]
  - [16.0368, 15.5909]
  speed: 0.431
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.7698, 7.1162]
  - [6.8841, 12.5517]
  speed: 1.017
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.5753, 7.4514]
  - [6.5372, 16.4503]
  speed: 1.141
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.0004, 15.8167]
  - [10.6845, 19.7531]
  - [16.9231, 19.046]
  speed: 0.725
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.6, 19.4878]
  - [6.0504, 19.0744]
  - [17.8329, 22.4319]
  speed: 0.979
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.3366, 12.4076]
  - [12.7012, 19.7111]
  speed: 0.519
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [0.744, 22.1384]
  - [12.9336, 23.1629]
  - [17.7097, 23.0889]
  speed: 1.123
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.7904, 15.6972]
  - [11.9, 13.6458]
  - [17.8414, 14.4099]
  speed: 0.961
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [2.7734, 12.1953]
  - [6.2828, 12.8902]
  - [16.0387, 13.7461]
  speed: 0.813
  radius: 0.25
  behaviour: oblivious
  loop: false
