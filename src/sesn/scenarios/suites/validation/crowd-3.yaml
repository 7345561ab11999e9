name: validation-crowd-3
description: Procedural crowd layout (width=22.85, length=32.72, density=0.00, people=14).
seed: 20006003
bounds: [0.0, 0.0, 22.8533, 32.7161]
robot:
  start: [6.5712, 2.9425, -0.7365]
  goal: [14.6243, 29.7323]
  step_limit: 1500
walls: []
obstacles:
- kind: machine
  shape: box
  position: [13.6119, 16.4247]
  yaw: 1.5708
  size: [2.2812, 1.6722]
speed_zones:
- name: slow
  v_max: 0.58
  polygon:
  - [6.7221, 7.9514]
  - [11.0859, 7.9514]
  - [11.0859, 13.1732]
  - [6.7221, 13.1732]
people:
- route:
  - [0.6, 5.7462]
  - [11.5329, 6.0482]
  - [20.3876, 7.7097]
  speed: 0.667
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.0838, 22.4929]
  - [5.5755, 27.1645]
  speed: 0.415
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [6.7573, 11.5065]
  - [4.7728, 19.3647]
  speed: 0.607
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.5168, 25.5082]
  - [15.8901, 28.1506]
  - [21.4162, 26.4413]
  speed: 0.471
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.8628, 11.8068]
  - [13.3329, 12.1007]
  - [22.0774, 12.8173]
  speed: 0.88
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.4619, 6.5847]
  - [5.7294, 11.316]
  speed: 0.61
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.6, 3.7133]
  - [10.4179, 3.273]
  - [22.0647, 3.4827]
  speed: 0.684
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [6.0462, 9.5891]
  - [4.2588, 15.7033]
  speed: 0.787
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [19.2866, 22.4965]
  - [18.6519, 31.9051]
  speed: 1.05
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.1725, 10.4799]
  - [10.2205, 10.4722]
  - [20.3816, 9.6594]
  speed: 0.89
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [17.0718, 3.1519]
  - [18.0738, 10.7786]
  speed: 0.783
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [0.7964, 3.4804]
  - [12.3371, 3.6571]
  - [20.0045, 2.4332]
  speed: 0.744
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.4315, 24.0387]
  - [6.9184, 24.1193]
  - [20.6767, 22.2662]
  speed: 0.656
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.8006, 19.4042]
  - [9.3588, 18.148]
  - [20.3211, 19.2927]
  speed: 0.984
  radius: 0.25
  behaviour: reactive
  loop: false
