name: test-gap-0
description: Procedural gap layout (width=12.37, length=22.34, gap=1.07, density=0.01,
  people=5).
seed: 30003000
bounds: [0.0, 0.0, 22.3351, 12.3674]
robot:
  start: [1.0337, 7.4243, -2.2157]
  goal: [19.367, 2.8434]
  step_limit: 1500
walls:
- start: [9.0625, 0.0]
  end: [9.0625, 9.4677]
  thickness: 0.2
- start: [9.0625, 10.54]
  end: [9.0625, 12.3674]
  thickness: 0.2
obstacles:
- kind: pillar
  shape: circle
  position: [4.2728, 6.5294]
  radius: 0.3395
- kind: pillar
  shape: circle
  position: [17.9261, 8.9121]
  radius: 0.3353
speed_zones: []
people:
- route:
  - [14.0631, 1.5251]
  - [15.0409, 9.692]
  speed: 1.188
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.66, 0.7006]
  - [13.222, 9.5746]
  speed: 0.933
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [21.026, 2.9615]
  - [21.3945, 9.7336]
  speed: 0.58
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.6399, 0.9123]
  - [1.8622, 11.0602]
  speed: 0.859
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.0237, 2.1937]
  - [19.4354, 11.0443]
  speed: 0.884
  radius: 0.25
  behaviour: reactive
  loop: false
