name: test-open-3
description: Procedural open layout (width=25.30, length=21.85, density=0.03, people=3).
seed: 30000003
bounds: [0.0, 0.0, 25.2967, 21.8523]
robot:
  start: [6.677, 2.0159, -0.6094]
  goal: [7.6703, 19.3148]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [1.7871, 17.2187]
  radius: 0.3427
- kind: stationary_person
  shape: circle
  position: [18.1919, 13.9783]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [23.4652, 15.9952]
  yaw: 1.5708
  size: [4.1334, 0.8778]
- kind: stationary_person
  shape: circle
  position: [18.5628, 11.2781]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [3.151, 10.9547]
  yaw: 3.1416
  size: [3.0744, 0.8373]
- kind: stationary_person
  shape: circle
  position: [4.4894, 12.9433]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [3.0014, 5.3159]
  radius: 0.25
- kind: stationary_person
  shape: circle
  position: [20.4364, 14.2975]
  radius: 0.25
- kind: machine
  shape: box
  position: [4.9394, 7.9831]
  yaw: 3.1416
  size: [1.9493, 1.5095]
- kind: shelving_unit
  shape: box
  position: [14.9393, 7.3751]
  yaw: 1.5708
  size: [4.8653, 1.1686]
- kind: machine
  shape: box
  position: [22.132, 7.5193]
  yaw: 1.5708
  size: [2.4711, 1.7012]
- kind: stacked_goods
  shape: box
  position: [4.6717, 15.5807]
  yaw: 3.0059
  size: [1.4798, 1.3891]
speed_zones: []
people:
- route:
  - [21.4583, 11.4189]
  - [22.5011, 19.1552]
  speed: 0.441
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [12.706, 7.7393]
  - [12.0852, 12.464]
  speed: 1.187
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [22.83, 12.8828]
  - [21.0995, 19.9001]
  speed: 0.637
  radius: 0.25
  behaviour: oblivious
  loop: false
