name: validation-shelving-4
description: Procedural shelving layout (width=25.32, length=34.34, aisle=1.63, rack_depth=1.65,
  people=1).
seed: 20001004
bounds: [0.0, 0.0, 34.3352, 25.3154]
robot:
  start: [31.789, 8.6266, -1.4957]
  goal: [4.6862, 11.1761]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [27.3816, 2.9926]
  yaw: 1.5708
  size: [1.6462, 4.998]
- kind: shelving_unit
  shape: box
  position: [22.6853, 2.9926]
  yaw: 1.5708
  size: [1.6462, 4.3944]
- kind: shelving_unit
  shape: box
  position: [18.041, 2.9926]
  yaw: 1.5708
  size: [1.6462, 4.8942]
- kind: shelving_unit
  shape: box
  position: [12.9912, 2.9926]
  yaw: 1.5708
  size: [1.6462, 5.2055]
- kind: shelving_unit
  shape: box
  position: [7.0953, 2.9926]
  yaw: 1.5708
  size: [1.6462, 3.5884]
- kind: shelving_unit
  shape: box
  position: [3.9339, 2.9926]
  yaw: 1.5708
  size: [1.6462, 2.7343]
- kind: shelving_unit
  shape: box
  position: [27.3915, 6.266]
  yaw: 1.5708
  size: [1.6462, 4.9781]
- kind: shelving_unit
  shape: box
  position: [23.3059, 6.266]
  yaw: 1.5708
  size: [1.6462, 3.1933]
- kind: shelving_unit
  shape: box
  position: [17.8182, 6.266]
  yaw: 1.5708
  size: [1.6462, 4.6717]
- kind: shelving_unit
  shape: box
  position: [13.9155, 6.266]
  yaw: 1.5708
  size: [1.6462, 3.1338]
- kind: shelving_unit
  shape: box
  position: [9.9794, 6.266]
  yaw: 1.5708
  size: [1.6462, 4.7383]
- kind: shelving_unit
  shape: box
  position: [5.6629, 6.266]
  yaw: 1.5708
  size: [1.6462, 3.8945]
- kind: shelving_unit
  shape: box
  position: [3.1412, 6.266]
  yaw: 1.5708
  size: [1.6462, 1.1489]
- kind: shelving_unit
  shape: box
  position: [26.8857, 9.5394]
  yaw: 1.5708
  size: [1.6462, 5.9898]
- kind: shelving_unit
  shape: box
  position: [19.4338, 9.5394]
  yaw: 1.5708
  size: [1.6462, 5.3576]
- kind: shelving_unit
  shape: box
  position: [14.5369, 9.5394]
  yaw: 1.5708
  size: [1.6462, 4.4362]
- kind: shelving_unit
  shape: box
  position: [7.7106, 9.5394]
  yaw: 1.5708
  size: [1.6462, 5.9771]
- kind: shelving_unit
  shape: box
  position: [3.6444, 9.5394]
  yaw: 1.5708
  size: [1.6462, 2.1553]
- kind: shelving_unit
  shape: box
  position: [27.0607, 12.8127]
  yaw: 1.5708
  size: [1.6462, 5.6398]
- kind: shelving_unit
  shape: box
  position: [20.3366, 12.8127]
  yaw: 1.5708
  size: [1.6462, 4.7145]
- kind: shelving_unit
  shape: box
  position: [16.4393, 12.8127]
  yaw: 1.5708
  size: [1.6462, 3.0802]
- kind: shelving_unit
  shape: box
  position: [12.9689, 12.8127]
  yaw: 1.5708
  size: [1.6462, 3.8607]
- kind: shelving_unit
  shape: box
  position: [9.2697, 12.8127]
  yaw: 1.5708
  size: [1.6462, 3.5376]
- kind: shelving_unit
  shape: box
  position: [5.0338, 12.8127]
  yaw: 1.5708
  size: [1.6462, 4.9341]
- kind: shelving_unit
  shape: box
  position: [27.7192, 16.0861]
  yaw: 1.5708
  size: [1.6462, 4.3227]
- kind: shelving_unit
  shape: box
  position: [21.2829, 16.0861]
  yaw: 1.5708
  size: [1.6462, 5.4148]
- kind: shelving_unit
  shape: box
  position: [15.8248, 16.0861]
  yaw: 1.5708
  size: [1.6462, 5.5014]
- kind: shelving_unit
  shape: box
  position: [10.7488, 16.0861]
  yaw: 1.5708
  size: [1.6462, 4.6505]
- kind: shelving_unit
  shape: box
  position: [6.0778, 16.0861]
  yaw: 1.5708
  size: [1.6462, 4.6916]
- kind: shelving_unit
  shape: box
  position: [3.1494, 16.0861]
  yaw: 1.5708
  size: [1.6462, 1.1652]
- kind: shelving_unit
  shape: box
  position: [27.9437, 19.3595]
  yaw: 1.5708
  size: [1.6462, 3.8738]
- kind: shelving_unit
  shape: box
  position: [24.2923, 19.3595]
  yaw: 1.5708
  size: [1.6462, 3.4291]
- kind: shelving_unit
  shape: box
  position: [20.1964, 19.3595]
  yaw: 1.5708
  size: [1.6462, 4.7627]
- kind: shelving_unit
  shape: box
  position: [15.3256, 19.3595]
  yaw: 1.5708
  size: [1.6462, 4.9788]
- kind: shelving_unit
  shape: box
  position: [10.3126, 19.3595]
  yaw: 1.5708
  size: [1.6462, 5.0473]
- kind: shelving_unit
  shape: box
  position: [5.26, 19.3595]
  yaw: 1.5708
  size: [1.6462, 5.0578]
speed_zones: []
people:
- route:
  - [31.3837, 2.1605]
  - [31.3837, 24.3224]
  speed: 0.498
  radius: 0.25
  behaviour: oblivious
  loop: false
