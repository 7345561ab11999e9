name: validation-gap-4
description: Procedural gap layout (width=18.26, length=16.00, gap=1.33, density=0.01,
  people=4).
seed: 20003004
bounds: [0.0, 0.0, 16.0022, 18.2552]
robot:
  start: [14.3814, 14.991, 2.3176]
  goal: [1.5646, 7.1823]
  step_limit: 1500
walls:
- start: [8.6019, 0.0]
  end: [8.6019, 10.6101]
  thickness: 0.2
- start: [8.6019, 11.9436]
  end: [8.6019, 18.2552]
  thickness: 0.2
obstacles:
- kind: stationary_person
  shape: circle
  position: [12.8671, 4.0124]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [1.8816, 8.8896]
  radius: 0.25
speed_zones: []
people:
- route:
  - [5.2279, 2.3229]
  - [5.913, 16.1746]
  speed: 1.086
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.785, 1.0211]
  - [14.8515, 16.8899]
  speed: 0.464
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.7508, 1.8448]
  - [2.7889, 17.2918]
  speed: 0.849
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [5.0641, 2.4942]
  - [4.4229, 16.6313]
  speed: 0.991
  radius: 0.25
  behaviour: reactive
  loop: false
