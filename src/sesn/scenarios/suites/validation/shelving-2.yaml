name: validation-shelving-2
description: Procedural shelving layout (width=18.12, length=21.64, aisle=1.41, rack_depth=1.28,
  people=1).
seed: 20001002
bounds: [0.0, 0.0, 18.1206, 21.6441]
robot:
  start: [8.7705, 2.6699, -3.119]
  goal: [4.3725, 17.9484]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [3.0308, 7.0853]
  yaw: 0.0
  size: [1.2762, 5.9142]
- kind: shelving_unit
  shape: box
  position: [3.0308, 11.8163]
  yaw: 0.0
  size: [1.2762, 3.5477]
- kind: shelving_unit
  shape: box
  position: [3.0308, 16.1642]
  yaw: 0.0
  size: [1.2762, 5.1481]
- kind: shelving_unit
  shape: box
  position: [5.7141, 6.0202]
  yaw: 0.0
  size: [1.2762, 3.7839]
- kind: shelving_unit
  shape: box
  position: [5.7141, 9.7871]
  yaw: 0.0
  size: [1.2762, 3.75]
- kind: shelving_unit
  shape: box
  position: [5.7141, 13.6643]
  yaw: 0.0
  size: [1.2762, 4.0044]
- kind: shelving_unit
  shape: box
  position: [5.7141, 18.1389]
  yaw: 0.0
  size: [1.2762, 1.7905]
- kind: shelving_unit
  shape: box
  position: [8.3974, 5.8985]
  yaw: 0.0
  size: [1.2762, 3.5405]
- kind: shelving_unit
  shape: box
  position: [8.3974, 9.273]
  yaw: 0.0
  size: [1.2762, 3.2086]
- kind: shelving_unit
  shape: box
  position: [8.3974, 13.1477]
  yaw: 0.0
  size: [1.2762, 4.5408]
- kind: shelving_unit
  shape: box
  position: [8.3974, 17.2262]
  yaw: 0.0
  size: [1.2762, 3.6161]
- kind: shelving_unit
  shape: box
  position: [11.0807, 6.7889]
  yaw: 0.0
  size: [1.2762, 5.3213]
- kind: shelving_unit
  shape: box
  position: [11.0807, 12.5366]
  yaw: 0.0
  size: [1.2762, 3.44]
- kind: shelving_unit
  shape: box
  position: [11.0807, 16.6212]
  yaw: 0.0
  size: [1.2762, 4.7291]
- kind: shelving_unit
  shape: box
  position: [13.764, 6.8976]
  yaw: 0.0
  size: [1.2762, 5.5389]
- kind: shelving_unit
  shape: box
  position: [13.764, 12.3945]
  yaw: 0.0
  size: [1.2762, 5.455]
- kind: shelving_unit
  shape: box
  position: [13.764, 17.0781]
  yaw: 0.0
  size: [1.2762, 3.9122]
speed_zones: []
people:
- route:
  - [6.9763, 10.1762]
  - [6.9763, 18.5342]
  speed: 1.018
  radius: 0.25
  behaviour: reactive
  loop: false
