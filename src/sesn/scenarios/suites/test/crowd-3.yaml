name: test-crowd-3
description: Procedural crowd layout (width=24.29, length=27.77, density=0.00, people=18).
seed: 30006003
bounds: [0.0, 0.0, 27.7708, 24.2866]
robot:
  start: [2.4119, 11.3015, -2.1614]
  goal: [25.1712, 6.5145]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [25.032, 14.8802]
  radius: 0.3297
speed_zones: []
people:
- route:
  - [19.4558, 21.3141]
  - [19.2271, 11.7416]
  - [18.1385, 2.1095]
  speed: 0.553
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [14.1835, 21.5446]
  - [21.4268, 19.7156]
  speed: 0.674
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.5063, 22.5889]
  - [16.4706, 16.8115]
  - [18.0861, 1.523]
  speed: 1.094
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.2016, 3.1947]
  - [25.1424, 3.5664]
  speed: 0.87
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.7109, 22.2447]
  - [14.9435, 14.8779]
  - [12.1703, 2.1798]
  speed: 0.872
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [13.2121, 22.5511]
  - [15.1614, 13.3702]
  - [15.2242, 2.1748]
  speed: 0.735
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.4532, 22.7285]
  - [18.1858, 16.3655]
  - [20.8061, 0.6781]
  speed: 1.097
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.442, 7.5377]
  - [11.6446, 5.8996]
  speed: 0.704
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.3215, 21.9349]
  - [2.6859, 11.4826]
  - [4.867, 1.3867]
  speed: 1.142
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.2299, 22.3472]
  - [14.4718, 15.9553]
  - [12.611, 1.9527]
  speed: 0.497
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [9.5245, 9.8406]
  - [15.8453, 9.6549]
  speed: 0.708
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.0405, 21.3503]
  - [8.0054, 10.0934]
  - [8.4857, 2.7533]
  speed: 0.498
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.6317, 8.9326]
  - [17.8143, 8.2506]
  speed: 0.654
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.2344, 10.7325]
  - [15.409, 12.4018]
  speed: 0.843
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.6943, 21.5051]
  - [11.6147, 15.3113]
  - [8.7021, 2.8709]
  speed: 0.658
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.9087, 6.947]
  - [23.2092, 7.9733]
  speed: 0.504
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [16.6618, 22.4868]
  - [21.0809, 22.0823]
  speed: 1.105
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.7084, 16.8688]
  - [7.8814, 18.5143]
  speed: 0.716
  radius: 0.25
  behaviour: reactive
  loop: false
