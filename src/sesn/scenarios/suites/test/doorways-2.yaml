name: test-doorways-2
description: Procedural doorways layout (width=20.25, length=41.76, walls=3, door=1.29,
  density=0.00, people=7).
seed: 30002002
bounds: [0.0, 0.0, 20.2496, 41.7648]
robot:
  start: [6.8932, 40.5587, -1.8411]
  goal: [13.5758, 1.4437]
  step_limit: 1500
walls:
- start: [0.0, 31.0563]
  end: [11.3442, 31.0563]
  thickness: 0.2
- start: [12.6392, 31.0563]
  end: [14.534, 31.0563]
  thickness: 0.2
- start: [15.5527, 31.0563]
  end: [20.2496, 31.0563]
  thickness: 0.2
- start: [0.0, 22.2939]
  end: [3.9263, 22.2939]
  thickness: 0.2
- start: [5.4942, 22.2939]
  end: [10.5569, 22.2939]
  thickness: 0.2
- start: [11.8519, 22.2939]
  end: [20.2496, 22.2939]
  thickness: 0.2
- start: [0.0, 11.5556]
  end: [9.6738, 11.5556]
  thickness: 0.2
- start: [10.9687, 11.5556]
  end: [20.2496, 11.5556]
  thickness: 0.2
obstacles:
- kind: stationary_person
  shape: circle
  position: [6.4015, 33.2842]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [10.6214, 28.8288]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [4.5187, 17.338]
  yaw: -1.5708
  size: [3.1691, 1.1878]
- kind: stacked_goods
  shape: box
  position: [14.4628, 5.3368]
  yaw: -0.1749
  size: [1.0068, 0.9283]
speed_zones:
- name: slow
  v_max: 0.52
  polygon:
  - [1.9333, 28.8007]
  - [6.8066, 28.8007]
  - [6.8066, 23.0933]
  - [1.9333, 23.0933]
people:
- route:
  - [1.7673, 4.8142]
  - [18.8751, 4.006]
  speed: 0.557
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.1394, 35.4581]
  - [17.3614, 36.4557]
  speed: 0.819
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.8833, 40.5458]
  - [18.1289, 41.1648]
  speed: 0.52
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.4479, 27.6391]
  - [18.1366, 27.423]
  speed: 0.662
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.5269, 27.3352]
  - [19.0557, 26.3926]
  speed: 1.132
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.9652, 2.4758]
  - [19.6436, 3.3506]
  speed: 1.03
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0275, 36.7734]
  - [19.1603, 37.5194]
  speed: 1.189
  radius: 0.25
  behaviour: reactive
  loop: false
