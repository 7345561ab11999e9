name: validation-crowd-1
description: Procedural crowd layout (width=24.73, length=28.03, density=0.00, people=17).
seed: 20006001
bounds: [0.0, 0.0, 24.7267, 28.0282]
robot:
  start: [8.7362, 1.9947, 0.1803]
  goal: [3.726, 26.3055]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [6.0227, 14.2095]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [4.163, 5.214]
  radius: 0.27
- kind: stacked_goods
  shape: box
  position: [15.1315, 6.8743]
  yaw: 2.6566
  size: [1.5151, 1.2748]
speed_zones: []
people:
- route:
  - [23.7708, 8.6032]
  - [16.0925, 7.9053]
  - [2.455, 11.6483]
  speed: 0.746
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [7.1326, 19.1771]
  - [6.9663, 27.4282]
  speed: 0.645
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.467, 3.1493]
  - [13.3936, 3.4243]
  - [2.2669, 3.1458]
  speed: 0.758
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.5122, 21.582]
  - [15.1173, 20.2041]
  - [2.2938, 22.1183]
  speed: 0.568
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.4703, 19.6292]
  - [21.174, 27.4282]
  speed: 1.089
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [23.6321, 25.8931]
  - [15.9209, 24.6663]
  - [2.6608, 24.6017]
  speed: 0.52
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.8014, 23.3688]
  - [15.0912, 23.7121]
  - [0.9404, 25.8043]
  speed: 0.613
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.9671, 12.9426]
  - [12.4811, 12.8839]
  - [2.2009, 9.3271]
  speed: 0.512
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.1226, 7.2803]
  - [8.6006, 13.0878]
  speed: 0.654
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.5726, 22.3471]
  - [15.79, 21.6019]
  - [1.4353, 20.9078]
  speed: 0.429
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.9353, 13.9764]
  - [11.3034, 17.5431]
  - [0.6957, 15.7224]
  speed: 0.611
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [4.2602, 18.5681]
  - [3.863, 27.3113]
  speed: 0.982
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.7374, 14.5561]
  - [8.9975, 16.4057]
  - [1.3371, 17.2943]
  speed: 0.646
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.5291, 13.5719]
  - [16.9227, 14.315]
  - [2.6371, 11.5625]
  speed: 1.127
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.7796, 19.7905]
  - [20.8381, 27.4282]
  speed: 0.576
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [22.9681, 24.1623]
  - [14.9638, 25.2525]
  - [2.6235, 27.3692]
  speed: 1.107
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [15.3859, 16.6304]
  - [16.565, 25.7896]
  speed: 0.446
  radius: 0.25
  behaviour: reactive
  loop: false
