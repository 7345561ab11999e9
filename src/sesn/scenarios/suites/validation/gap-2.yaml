name: validation-gap-2
description: Procedural gap layout (width=16.38, length=21.32, gap=1.01, density=0.01,
  people=0).
seed: 20003002
bounds: [0.0, 0.0, 16.3832, 21.3159]
robot:
  start: [4.4668, 1.1095, -3.0983]
  goal: [3.0544, 19.288]
  step_limit: 1500
walls:
- start: [0.0, 10.4121]
  end: [8.2562, 10.4121]
  thickness: 0.2
- start: [9.2638, 10.4121]
  end: [16.3832, 10.4121]
  thickness: 0.2
obstacles:
- kind: pillar
  shape: circle
  position: [10.9182, 7.0793]
  radius: 0.2825
- kind: stationary_person
  shape: circle
  position: [1.5533, 19.0408]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [11.0444, 13.0961]
  radius: 0.3029
speed_zones:
- name: slow
  v_max: 0.46
  polygon:
  - [6.7056, 3.0667]
  - [11.3392, 3.0667]
  - [11.3392, 7.1506]
  - [6.7056, 7.1506]
people: []
