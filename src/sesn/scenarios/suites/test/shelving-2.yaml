name: test-shelving-2
description: Procedural shelving layout (width=19.11, length=27.17, aisle=1.96, rack_depth=0.89,
  people=8).
seed: 30001002
bounds: [0.0, 0.0, 27.1678, 19.1063]
robot:
  start: [2.3266, 4.1781, -3.0204]
  goal: [26.0841, 11.9214]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [6.6963, 16.2078]
  yaw: -1.5708
  size: [0.8942, 4.3432]
- kind: shelving_unit
  shape: box
  position: [11.988, 16.2078]
  yaw: -1.5708
  size: [0.8942, 3.7114]
- kind: shelving_unit
  shape: box
  position: [18.0793, 16.2078]
  yaw: -1.5708
  size: [0.8942, 4.667]
- kind: shelving_unit
  shape: box
  position: [22.8674, 16.2078]
  yaw: -1.5708
  size: [0.8942, 4.9091]
- kind: shelving_unit
  shape: box
  position: [26.2449, 16.2078]
  yaw: -1.5708
  size: [0.8942, 1.8458]
- kind: shelving_unit
  shape: box
  position: [6.2041, 13.3502]
  yaw: -1.5708
  size: [0.8942, 3.3589]
- kind: shelving_unit
  shape: box
  position: [10.2032, 13.3502]
  yaw: -1.5708
  size: [0.8942, 4.6392]
- kind: shelving_unit
  shape: box
  position: [16.4806, 13.3502]
  yaw: -1.5708
  size: [0.8942, 4.2138]
- kind: shelving_unit
  shape: box
  position: [22.5736, 13.3502]
  yaw: -1.5708
  size: [0.8942, 4.2835]
- kind: shelving_unit
  shape: box
  position: [25.9416, 13.3502]
  yaw: -1.5708
  size: [0.8942, 2.4524]
- kind: shelving_unit
  shape: box
  position: [7.0709, 10.4926]
  yaw: -1.5708
  size: [0.8942, 5.0925]
- kind: shelving_unit
  shape: box
  position: [12.3076, 10.4926]
  yaw: -1.5708
  size: [0.8942, 5.3809]
- kind: shelving_unit
  shape: box
  position: [19.2951, 10.4926]
  yaw: -1.5708
  size: [0.8942, 4.6879]
- kind: shelving_unit
  shape: box
  position: [24.1866, 10.4926]
  yaw: -1.5708
  size: [0.8942, 5.0952]
- kind: shelving_unit
  shape: box
  position: [7.3917, 7.635]
  yaw: -1.5708
  size: [0.8942, 5.734]
- kind: shelving_unit
  shape: box
  position: [13.4029, 7.635]
  yaw: -1.5708
  size: [0.8942, 3.6026]
- kind: shelving_unit
  shape: box
  position: [17.4014, 7.635]
  yaw: -1.5708
  size: [0.8942, 4.3943]
- kind: shelving_unit
  shape: box
  position: [21.2443, 7.635]
  yaw: -1.5708
  size: [0.8942, 3.2916]
- kind: shelving_unit
  shape: box
  position: [25.029, 7.635]
  yaw: -1.5708
  size: [0.8942, 4.2777]
- kind: shelving_unit
  shape: box
  position: [6.2344, 4.7773]
  yaw: -1.5708
  size: [0.8942, 3.4194]
- kind: shelving_unit
  shape: box
  position: [10.9238, 4.7773]
  yaw: -1.5708
  size: [0.8942, 5.9593]
- kind: shelving_unit
  shape: box
  position: [16.2134, 4.7773]
  yaw: -1.5708
  size: [0.8942, 4.6199]
- kind: shelving_unit
  shape: box
  position: [22.6016, 4.7773]
  yaw: -1.5708
  size: [0.8942, 5.5158]
- kind: shelving_unit
  shape: box
  position: [26.2637, 4.7773]
  yaw: -1.5708
  size: [0.8942, 1.8083]
speed_zones: []
people:
- route:
  - [1.2253, 16.9425]
  - [1.2253, 2.156]
  speed: 1.183
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.4371, 14.8098]
  - [24.9317, 14.8098]
  speed: 0.705
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.1063, 11.7719]
  - [16.2887, 11.7719]
  speed: 0.554
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [17.9601, 14.7002]
  - [24.5898, 14.7002]
  speed: 0.924
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.9573, 14.5844]
  - [19.7026, 14.5844]
  speed: 0.651
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.292, 11.8261]
  - [12.3828, 11.8261]
  speed: 0.824
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.6502, 16.1925]
  - [3.6502, 0.9521]
  speed: 0.859
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.446, 12.0504]
  - [18.9356, 12.0504]
  speed: 0.411
  radius: 0.25
  behaviour: reactive
  loop: false
