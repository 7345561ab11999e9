name: validation-open-4
description: Procedural open layout (width=20.47, length=27.88, density=0.02, people=0).
seed: 20000004
bounds: [0.0, 0.0, 20.4657, 27.8781]
robot:
  start: [13.9159, 2.1824, 2.5865]
  goal: [16.4466, 26.0519]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [15.4432, 17.4103]
  yaw: 2.1533
  size: [1.5611, 1.3939]
- kind: shelving_unit
  shape: box
  position: [5.675, 8.3946]
  yaw: 3.1416
  size: [4.7529, 0.9287]
- kind: machine
  shape: box
  position: [6.5433, 2.4632]
  yaw: 3.1416
  size: [2.0423, 1.3392]
- kind: stationary_person
  shape: circle
  position: [16.8216, 19.3285]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [12.9947, 19.953]
  radius: 0.2895
- kind: stacked_goods
  shape: box
  position: [5.1374, 5.1334]
  yaw: 2.5774
  size: [1.1209, 1.11]
- kind: machine
  shape: box
  position: [14.1791, 11.8218]
  yaw: 3.1416
  size: [2.2294, 1.2424]
- kind: stacked_goods
  shape: box
  position: [8.1183, 12.3341]
  yaw: 2.9119
  size: [1.0973, 0.8786]
- kind: machine
  shape: box
  position: [3.0394, 16.2986]
  yaw: 3.1416
  size: [1.7447, 1.6994]
- kind: machine
  shape: box
  position: [12.1075, 22.5337]
  yaw: 3.1416
  size: [2.0115, 1.5138]
- kind: stacked_goods
  shape: box
  position: [14.9737, 7.2878]
  yaw: 1.6661
  size: [1.1308, 0.9739]
- kind: stacked_goods
  shape: box
  position: [11.9788, 6.874]
  yaw: 2.0475
  size: [1.3905, 1.1361]
speed_zones: []
people: []
