name: validation-paper-style-4
description: 'Paper-style map: 25 x 40 m, 20 static obstacles, 11 walking people (seed
  20900004).'
seed: 20900004
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [22.0, 1.5, 1.5708]
  goal: [3.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [22.3513, 7.96]
  yaw: 0.8551
  size: [1.0132, 0.9254]
- kind: pillar
  shape: circle
  position: [11.0136, 2.6179]
  radius: 0.2564
- kind: stationary_person
  shape: circle
  position: [17.0719, 2.8709]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [18.973, 29.6429]
  radius: 0.2704
- kind: shelving_unit
  shape: box
  position: [13.983, 36.7252]
  yaw: 0.0
  size: [4.1325, 0.9254]
- kind: stationary_person
  shape: circle
  position: [2.8297, 4.0434]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [18.6364, 25.4761]
  radius: 0.287
- kind: stacked_goods
  shape: box
  position: [14.3829, 7.3756]
  yaw: 1.2398
  size: [1.4163, 1.3627]
- kind: pillar
  shape: circle
  position: [16.9821, 15.6371]
  radius: 0.3439
- kind: shelving_unit
  shape: box
  position: [9.4473, 11.6327]
  yaw: 0.0
  size: [3.7744, 0.9404]
- kind: shelving_unit
  shape: box
  position: [9.6985, 16.6794]
  yaw: 0.0
  size: [3.72, 0.8844]
- kind: pillar
  shape: circle
  position: [3.8994, 23.31]
  radius: 0.33
- kind: stacked_goods
  shape: box
  position: [19.4623, 22.7268]
  yaw: 0.0638
  size: [1.4888, 1.226]
- kind: pillar
  shape: circle
  position: [21.175, 25.5577]
  radius: 0.3174
- kind: stacked_goods
  shape: box
  position: [3.3363, 19.0311]
  yaw: 1.2913
  size: [1.0365, 1.0087]
- kind: stacked_goods
  shape: box
  position: [2.6326, 32.5742]
  yaw: 0.2671
  size: [1.4335, 1.4025]
- kind: stationary_person
  shape: circle
  position: [17.4372, 7.4275]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [16.1714, 9.9753]
  radius: 0.2654
- kind: shelving_unit
  shape: box
  position: [20.3786, 37.9235]
  yaw: 0.0
  size: [3.7791, 0.8226]
- kind: shelving_unit
  shape: box
  position: [8.6072, 32.0342]
  yaw: 1.5708
  size: [4.5661, 1.0282]
speed_zones: []
people:
- route:
  - [1.8183, 4.4498]
  - [10.0133, 7.2545]
  - [20.2681, 4.4626]
  speed: 0.446
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.0555, 7.9186]
  - [14.0475, 9.4289]
  - [21.3887, 8.9973]
  speed: 0.794
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.213, 11.0801]
  - [15.8931, 8.7442]
  - [20.4671, 9.0743]
  speed: 0.638
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.7906, 9.3691]
  - [18.139, 17.2073]
  speed: 0.581
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.4593, 18.3622]
  - [9.3717, 17.6792]
  - [22.3753, 16.7686]
  speed: 0.942
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.8071, 20.138]
  - [10.2903, 21.7071]
  - [22.2628, 18.9904]
  speed: 0.684
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [3.4624, 24.4258]
  - [13.2546, 24.2943]
  - [23.5492, 24.453]
  speed: 0.505
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.5032, 22.8414]
  - [11.6254, 30.9284]
  speed: 0.867
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.7382, 28.8776]
  - [10.7836, 28.8355]
  - [23.5015, 27.936]
  speed: 0.49
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.2483, 28.4444]
  - [11.4314, 29.6654]
  - [23.3185, 28.3829]
  speed: 0.957
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.3084, 34.7138]
  - [13.8211, 35.3424]
  - [23.2534, 34.8687]
  speed: 0.514
  radius: 0.25
  behaviour: reactive
  loop: false
