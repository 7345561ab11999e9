name: validation-shelving-1
description: Procedural shelving layout (width=22.21, length=33.12, aisle=1.47, rack_depth=1.92,
  people=7).
seed: 20001001
bounds: [0.0, 0.0, 22.214, 33.1189]
robot:
  start: [4.7958, 2.994, -0.2448]
  goal: [8.0445, 32.3125]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [2.9565, 6.4567]
  yaw: 0.0
  size: [1.9236, 3.5111]
- kind: shelving_unit
  shape: box
  position: [2.9565, 11.0284]
  yaw: 0.0
  size: [1.9236, 5.6321]
- kind: shelving_unit
  shape: box
  position: [2.9565, 17.1826]
  yaw: 0.0
  size: [1.9236, 3.4897]
- kind: shelving_unit
  shape: box
  position: [2.9565, 20.739]
  yaw: 0.0
  size: [1.9236, 3.6229]
- kind: shelving_unit
  shape: box
  position: [2.9565, 25.2796]
  yaw: 0.0
  size: [1.9236, 5.4584]
- kind: shelving_unit
  shape: box
  position: [2.9565, 30.0735]
  yaw: 0.0
  size: [1.9236, 4.1293]
- kind: shelving_unit
  shape: box
  position: [2.9565, 32.6285]
  yaw: 0.0
  size: [1.9236, 0.9808]
- kind: shelving_unit
  shape: box
  position: [6.3485, 6.9781]
  yaw: 0.0
  size: [1.9236, 4.554]
- kind: shelving_unit
  shape: box
  position: [6.3485, 11.8697]
  yaw: 0.0
  size: [1.9236, 5.2292]
- kind: shelving_unit
  shape: box
  position: [6.3485, 16.9971]
  yaw: 0.0
  size: [1.9236, 5.0255]
- kind: shelving_unit
  shape: box
  position: [6.3485, 23.2008]
  yaw: 0.0
  size: [1.9236, 3.8629]
- kind: shelving_unit
  shape: box
  position: [6.3485, 28.1114]
  yaw: 0.0
  size: [1.9236, 3.1322]
- kind: shelving_unit
  shape: box
  position: [6.3485, 31.3982]
  yaw: 0.0
  size: [1.9236, 3.4414]
- kind: shelving_unit
  shape: box
  position: [9.7405, 6.403]
  yaw: 0.0
  size: [1.9236, 3.4037]
- kind: shelving_unit
  shape: box
  position: [9.7405, 10.3796]
  yaw: 0.0
  size: [1.9236, 4.5496]
- kind: shelving_unit
  shape: box
  position: [9.7405, 14.2681]
  yaw: 0.0
  size: [1.9236, 3.2273]
- kind: shelving_unit
  shape: box
  position: [9.7405, 17.9226]
  yaw: 0.0
  size: [1.9236, 4.0815]
- kind: shelving_unit
  shape: box
  position: [9.7405, 22.4857]
  yaw: 0.0
  size: [1.9236, 5.0447]
- kind: shelving_unit
  shape: box
  position: [9.7405, 27.6385]
  yaw: 0.0
  size: [1.9236, 5.2609]
- kind: shelving_unit
  shape: box
  position: [9.7405, 32.5504]
  yaw: 0.0
  size: [1.9236, 1.1371]
- kind: shelving_unit
  shape: box
  position: [13.1325, 7.1459]
  yaw: 0.0
  size: [1.9236, 4.8894]
- kind: shelving_unit
  shape: box
  position: [13.1325, 11.8846]
  yaw: 0.0
  size: [1.9236, 4.5881]
- kind: shelving_unit
  shape: box
  position: [13.1325, 17.7386]
  yaw: 0.0
  size: [1.9236, 3.1889]
- kind: shelving_unit
  shape: box
  position: [13.1325, 22.1792]
  yaw: 0.0
  size: [1.9236, 5.6923]
- kind: shelving_unit
  shape: box
  position: [13.1325, 28.2156]
  yaw: 0.0
  size: [1.9236, 3.2716]
- kind: shelving_unit
  shape: box
  position: [13.1325, 32.1415]
  yaw: 0.0
  size: [1.9236, 1.9548]
- kind: shelving_unit
  shape: box
  position: [16.5245, 7.4312]
  yaw: 0.0
  size: [1.9236, 5.4602]
- kind: shelving_unit
  shape: box
  position: [16.5245, 12.9869]
  yaw: 0.0
  size: [1.9236, 5.651]
- kind: shelving_unit
  shape: box
  position: [16.5245, 17.4407]
  yaw: 0.0
  size: [1.9236, 3.2566]
- kind: shelving_unit
  shape: box
  position: [16.5245, 21.9739]
  yaw: 0.0
  size: [1.9236, 5.8097]
- kind: shelving_unit
  shape: box
  position: [16.5245, 26.6481]
  yaw: 0.0
  size: [1.9236, 3.5388]
- kind: shelving_unit
  shape: box
  position: [16.5245, 30.7682]
  yaw: 0.0
  size: [1.9236, 4.7015]
speed_zones: []
people:
- route:
  - [14.9875, 27.3043]
  - [14.9875, 32.5189]
  speed: 0.767
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.8048, 15.1501]
  - [14.8048, 19.637]
  speed: 0.417
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.6081, 14.5836]
  - [4.6081, 20.9497]
  speed: 0.713
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.7843, 0.8924]
  - [20.255, 0.8924]
  speed: 0.81
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.7544, 3.5102]
  - [20.887, 3.5102]
  speed: 0.881
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.776, 28.4846]
  - [14.776, 32.5189]
  speed: 0.407
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.5067, 1.0431]
  - [21.1012, 1.0431]
  speed: 1.001
  radius: 0.25
  behaviour: reactive
  loop: false
