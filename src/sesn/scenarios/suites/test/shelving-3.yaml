name: test-shelving-3
description: Procedural shelving layout (width=28.81, length=31.86, aisle=1.53, rack_depth=1.62,
  people=4).
seed: 30001003
bounds: [0.0, 0.0, 31.8625, 28.8101]
robot:
  start: [1.1489, 20.9632, -2.17]
  goal: [30.308, 17.4229]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [7.5516, 3.2242]
  yaw: 1.5708
  size: [1.6244, 5.8854]
- kind: shelving_unit
  shape: box
  position: [14.2802, 3.2242]
  yaw: 1.5708
  size: [1.6244, 4.5162]
- kind: shelving_unit
  shape: box
  position: [21.2174, 3.2242]
  yaw: 1.5708
  size: [1.6244, 5.8247]
- kind: shelving_unit
  shape: box
  position: [25.8764, 3.2242]
  yaw: 1.5708
  size: [1.6244, 3.4933]
- kind: shelving_unit
  shape: box
  position: [29.7428, 3.2242]
  yaw: 1.5708
  size: [1.6244, 4.2394]
- kind: shelving_unit
  shape: box
  position: [6.8823, 6.3795]
  yaw: 1.5708
  size: [1.6244, 4.5468]
- kind: shelving_unit
  shape: box
  position: [11.4685, 6.3795]
  yaw: 1.5708
  size: [1.6244, 4.6255]
- kind: shelving_unit
  shape: box
  position: [16.0942, 6.3795]
  yaw: 1.5708
  size: [1.6244, 4.6261]
- kind: shelving_unit
  shape: box
  position: [21.9777, 6.3795]
  yaw: 1.5708
  size: [1.6244, 3.7707]
- kind: shelving_unit
  shape: box
  position: [26.8584, 6.3795]
  yaw: 1.5708
  size: [1.6244, 5.9906]
- kind: shelving_unit
  shape: box
  position: [30.8581, 6.3795]
  yaw: 1.5708
  size: [1.6244, 2.0088]
- kind: shelving_unit
  shape: box
  position: [6.2449, 9.5347]
  yaw: 1.5708
  size: [1.6244, 3.2721]
- kind: shelving_unit
  shape: box
  position: [9.9587, 9.5347]
  yaw: 1.5708
  size: [1.6244, 4.1556]
- kind: shelving_unit
  shape: box
  position: [14.2541, 9.5347]
  yaw: 1.5708
  size: [1.6244, 4.4351]
- kind: shelving_unit
  shape: box
  position: [18.0514, 9.5347]
  yaw: 1.5708
  size: [1.6244, 3.1595]
- kind: shelving_unit
  shape: box
  position: [22.2682, 9.5347]
  yaw: 1.5708
  size: [1.6244, 5.2742]
- kind: shelving_unit
  shape: box
  position: [27.1045, 9.5347]
  yaw: 1.5708
  size: [1.6244, 4.3984]
- kind: shelving_unit
  shape: box
  position: [30.5831, 9.5347]
  yaw: 1.5708
  size: [1.6244, 2.5589]
- kind: shelving_unit
  shape: box
  position: [6.6542, 12.69]
  yaw: 1.5708
  size: [1.6244, 4.0906]
- kind: shelving_unit
  shape: box
  position: [10.7421, 12.69]
  yaw: 1.5708
  size: [1.6244, 4.0854]
- kind: shelving_unit
  shape: box
  position: [15.7451, 12.69]
  yaw: 1.5708
  size: [1.6244, 5.9204]
- kind: shelving_unit
  shape: box
  position: [22.8219, 12.69]
  yaw: 1.5708
  size: [1.6244, 5.8196]
- kind: shelving_unit
  shape: box
  position: [28.808, 12.69]
  yaw: 1.5708
  size: [1.6244, 3.6674]
- kind: shelving_unit
  shape: box
  position: [31.2521, 12.69]
  yaw: 1.5708
  size: [1.6244, 1.2209]
- kind: shelving_unit
  shape: box
  position: [6.1801, 15.8452]
  yaw: 1.5708
  size: [1.6244, 3.1425]
- kind: shelving_unit
  shape: box
  position: [11.1239, 15.8452]
  yaw: 1.5708
  size: [1.6244, 3.1348]
- kind: shelving_unit
  shape: box
  position: [14.4205, 15.8452]
  yaw: 1.5708
  size: [1.6244, 3.4585]
- kind: shelving_unit
  shape: box
  position: [17.861, 15.8452]
  yaw: 1.5708
  size: [1.6244, 3.4225]
- kind: shelving_unit
  shape: box
  position: [21.3767, 15.8452]
  yaw: 1.5708
  size: [1.6244, 3.6088]
- kind: shelving_unit
  shape: box
  position: [25.9537, 15.8452]
  yaw: 1.5708
  size: [1.6244, 5.5452]
- kind: shelving_unit
  shape: box
  position: [31.0204, 15.8452]
  yaw: 1.5708
  size: [1.6244, 1.6842]
- kind: shelving_unit
  shape: box
  position: [6.8227, 19.0005]
  yaw: 1.5708
  size: [1.6244, 4.4277]
- kind: shelving_unit
  shape: box
  position: [10.6915, 19.0005]
  yaw: 1.5708
  size: [1.6244, 3.3098]
- kind: shelving_unit
  shape: box
  position: [13.9564, 19.0005]
  yaw: 1.5708
  size: [1.6244, 3.2199]
- kind: shelving_unit
  shape: box
  position: [18.1908, 19.0005]
  yaw: 1.5708
  size: [1.6244, 5.2489]
- kind: shelving_unit
  shape: box
  position: [23.4497, 19.0005]
  yaw: 1.5708
  size: [1.6244, 5.269]
- kind: shelving_unit
  shape: box
  position: [28.4942, 19.0005]
  yaw: 1.5708
  size: [1.6244, 4.82]
- kind: shelving_unit
  shape: box
  position: [31.3834, 19.0005]
  yaw: 1.5708
  size: [1.6244, 0.9583]
- kind: shelving_unit
  shape: box
  position: [6.3362, 22.1557]
  yaw: 1.5708
  size: [1.6244, 3.4546]
- kind: shelving_unit
  shape: box
  position: [10.5063, 22.1557]
  yaw: 1.5708
  size: [1.6244, 4.8856]
- kind: shelving_unit
  shape: box
  position: [15.7432, 22.1557]
  yaw: 1.5708
  size: [1.6244, 5.5882]
- kind: shelving_unit
  shape: box
  position: [21.4088, 22.1557]
  yaw: 1.5708
  size: [1.6244, 5.7429]
- kind: shelving_unit
  shape: box
  position: [26.045, 22.1557]
  yaw: 1.5708
  size: [1.6244, 3.5296]
- kind: shelving_unit
  shape: box
  position: [29.4699, 22.1557]
  yaw: 1.5708
  size: [1.6244, 3.3202]
- kind: shelving_unit
  shape: box
  position: [31.4963, 22.1557]
  yaw: 1.5708
  size: [1.6244, 0.7326]
- kind: shelving_unit
  shape: box
  position: [6.613, 25.311]
  yaw: 1.5708
  size: [1.6244, 4.0083]
- kind: shelving_unit
  shape: box
  position: [11.8876, 25.311]
  yaw: 1.5708
  size: [1.6244, 3.6867]
- kind: shelving_unit
  shape: box
  position: [16.6228, 25.311]
  yaw: 1.5708
  size: [1.6244, 5.7838]
- kind: shelving_unit
  shape: box
  position: [23.4938, 25.311]
  yaw: 1.5708
  size: [1.6244, 5.2624]
- kind: shelving_unit
  shape: box
  position: [28.9937, 25.311]
  yaw: 1.5708
  size: [1.6244, 5.7376]
speed_zones: []
people:
- route:
  - [3.0566, 0.6068]
  - [3.0566, 27.5957]
  speed: 1.19
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [25.8763, 17.3855]
  - [31.2625, 17.3855]
  speed: 1.048
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.1246, 2.496]
  - [3.1246, 26.5273]
  speed: 0.628
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.7524, 17.2793]
  - [28.2969, 17.2793]
  speed: 0.743
  radius: 0.25
  behaviour: reactive
  loop: false
