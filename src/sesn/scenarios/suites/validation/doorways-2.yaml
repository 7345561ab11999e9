name: validation-doorways-2
description: Procedural doorways layout (width=22.80, length=34.15, walls=2, door=1.50,
  density=0.00, people=4).
seed: 20002002
bounds: [0.0, 0.0, 22.7993, 34.1512]
robot:
  start: [17.5007, 32.9984, 0.9416]
  goal: [3.1704, 2.6034]
  step_limit: 1500
walls:
- start: [22.7993, 23.4386]
  end: [15.0974, 23.4386]
  thickness: 0.2
- start: [13.8751, 23.4386]
  end: [7.9394, 23.4386]
  thickness: 0.2
- start: [6.4429, 23.4386]
  end: [0.0, 23.4386]
  thickness: 0.2
- start: [22.7993, 12.2565]
  end: [18.8628, 12.2565]
  thickness: 0.2
- start: [17.3663, 12.2565]
  end: [0.0, 12.2565]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [16.1024, 28.6281]
  yaw: -1.6649
  size: [1.1248, 1.0193]
- kind: stationary_person
  shape: circle
  position: [9.3918, 21.3715]
  radius: 0.25
- kind: pillar
  shape: circle
  position: [15.1754, 5.9931]
  radius: 0.2909
speed_zones: []
people:
- route:
  - [20.4829, 1.5865]
  - [1.2016, 1.0451]
  speed: 1.042
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.3537, 3.9092]
  - [2.5403, 3.6324]
  speed: 0.539
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.5839, 30.37]
  - [2.0131, 30.1152]
  speed: 0.644
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.993, 7.0429]
  - [0.6043, 6.5486]
  speed: 0.824
  radius: 0.25
  behaviour: oblivious
  loop: false
