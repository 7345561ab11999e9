name: validation-long_haul-4
description: Procedural long_haul layout (width=13.40, length=65.39, density=0.01,
  people=6).
seed: 20005004
bounds: [0.0, 0.0, 13.3976, 65.3866]
robot:
  start: [6.7642, 1.8395, -2.8167]
  goal: [3.6768, 63.8398]
  step_limit: 1899
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [11.5116, 2.4814]
  radius: 0.3994
- kind: stacked_goods
  shape: box
  position: [3.55, 20.1512]
  yaw: 0.0117
  size: [1.3314, 1.1927]
- kind: machine
  shape: box
  position: [8.3635, 10.8921]
  yaw: 0.0
  size: [2.2925, 1.7572]
- kind: shelving_unit
  shape: box
  position: [3.1883, 27.5138]
  yaw: 0.0
  size: [3.6689, 1.1183]
- kind: shelving_unit
  shape: box
  position: [8.5313, 60.4347]
  yaw: 0.0
  size: [3.3705, 1.0768]
- kind: shelving_unit
  shape: box
  position: [4.9669, 34.524]
  yaw: 1.5708
  size: [4.7081, 0.8767]
- kind: stacked_goods
  shape: box
  position: [6.3471, 39.4598]
  yaw: 0.0975
  size: [1.2927, 1.2708]
speed_zones: []
people:
- route:
  - [1.4514, 53.2161]
  - [9.0073, 55.5388]
  - [11.9599, 56.0116]
  speed: 0.954
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.3352, 15.4158]
  - [11.0732, 24.9904]
  speed: 0.904
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.9573, 57.8003]
  - [7.9392, 58.1618]
  - [12.327, 57.246]
  speed: 0.786
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [8.3749, 49.295]
  - [7.8093, 55.481]
  speed: 0.919
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0637, 41.6383]
  - [6.2922, 40.6481]
  - [11.7158, 42.9428]
  speed: 0.613
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.5614, 52.2028]
  - [6.5289, 52.8756]
  - [10.8006, 54.5404]
  speed: 1.196
  radius: 0.25
  behaviour: oblivious
  loop: false
