name: test-doorways-3
description: Procedural doorways layout (width=21.85, length=38.10, walls=3, door=1.28,
  density=0.00, people=0).
seed: 30002003
bounds: [0.0, 0.0, 38.0969, 21.852]
robot:
  start: [36.7383, 10.0762, 0.5087]
  goal: [1.4544, 17.4572]
  step_limit: 1500
walls:
- start: [29.2763, 21.852]
  end: [29.2763, 6.8809]
  thickness: 0.2
- start: [29.2763, 5.5979]
  end: [29.2763, 0.0]
  thickness: 0.2
- start: [19.3052, 21.852]
  end: [19.3052, 14.6491]
  thickness: 0.2
- start: [19.3052, 13.1809]
  end: [19.3052, 7.0227]
  thickness: 0.2
- start: [19.3052, 5.7397]
  end: [19.3052, 0.0]
  thickness: 0.2
- start: [8.3595, 21.852]
  end: [8.3595, 17.2553]
  thickness: 0.2
- start: [8.3595, 15.997]
  end: [8.3595, 8.938]
  thickness: 0.2
- start: [8.3595, 7.655]
  end: [8.3595, 0.0]
  thickness: 0.2
obstacles: []
speed_zones:
- name: slow
  v_max: 0.46
  polygon:
  - [35.2482, 19.2078]
  - [35.2482, 14.6652]
  - [29.775, 14.6652]
  - [29.775, 19.2078]
people: []
