name: test-crowd-4
description: Procedural crowd layout (width=19.86, length=27.29, density=0.00, people=23).
seed: 30006004
bounds: [0.0, 0.0, 19.865, 27.2855]
robot:
  start: [5.5777, 1.7242, 2.4309]
  goal: [1.6954, 24.3945]
  step_limit: 1500
walls: []
obstacles:
- kind: stationary_person
  shape: circle
  position: [8.7838, 1.5734]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [11.7617, 8.8594]
  yaw: 0.0
  size: [3.6599, 0.8477]
speed_zones: []
people:
- route:
  - [8.504, 10.5441]
  - [10.0366, 19.648]
  speed: 0.751
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0945, 6.4676]
  - [6.3847, 5.5022]
  - [17.4805, 5.4828]
  speed: 1.087
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.3677, 12.381]
  - [7.9294, 14.4204]
  - [18.5163, 11.2334]
  speed: 1.106
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.565, 4.7027]
  - [8.3421, 3.3277]
  - [17.5816, 2.9257]
  speed: 1.062
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.7399, 13.3726]
  - [4.3221, 21.3491]
  speed: 1.092
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [5.2203, 15.3971]
  - [7.211, 23.9402]
  speed: 0.839
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.8365, 16.1906]
  - [13.4243, 16.2241]
  - [17.5866, 13.6837]
  speed: 0.765
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.9328, 22.9268]
  - [8.1776, 24.5232]
  - [18.3834, 25.4373]
  speed: 0.483
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0427, 13.4311]
  - [7.5426, 12.8122]
  - [18.1391, 11.5406]
  speed: 1.101
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [2.7679, 7.5082]
  - [11.5406, 4.5984]
  - [18.6073, 6.5794]
  speed: 1.182
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.2903, 10.3958]
  - [0.6, 16.7299]
  speed: 0.813
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.6454, 21.6256]
  - [12.7929, 20.5384]
  - [19.2125, 19.4688]
  speed: 0.915
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.0909, 6.1931]
  - [13.0715, 6.1083]
  - [17.2639, 5.4106]
  speed: 0.725
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.7259, 20.7133]
  - [8.29, 20.8705]
  - [17.6277, 18.2213]
  speed: 0.643
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [2.5947, 21.2711]
  - [13.1939, 21.4185]
  - [19.0636, 19.247]
  speed: 0.563
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.1391, 16.0573]
  - [11.5226, 12.7093]
  - [18.454, 15.9849]
  speed: 0.624
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [8.0091, 11.1905]
  - [7.2894, 15.2271]
  speed: 0.792
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.7463, 3.3167]
  - [12.7805, 4.763]
  - [17.947, 4.8528]
  speed: 0.427
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [0.8857, 3.1753]
  - [9.2526, 2.5609]
  - [17.7037, 3.6703]
  speed: 0.753
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.1516, 13.6752]
  - [14.4757, 18.4203]
  speed: 0.999
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [7.5363, 12.1868]
  - [7.807, 21.5066]
  speed: 0.646
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [1.753, 10.8181]
  - [9.3393, 11.0642]
  - [18.5985, 13.0882]
  speed: 0.882
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [2.7909, 17.2929]
  - [6.188, 18.225]
  - [18.0152, 17.3618]
  speed: 1.156
  radius: 0.25
  behaviour: reactive
  loop: false
