name: test-shelving-4
description: Procedural shelving layout (width=19.25, length=25.96, aisle=1.50, rack_depth=1.09,
  people=8).
seed: 30001004
bounds: [0.0, 0.0, 19.2543, 25.9554]
robot:
  start: [5.6341, 1.0942, -2.8749]
  goal: [10.036, 25.0582]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [16.5178, 7.039]
  yaw: 3.1416
  size: [1.0921, 4.1645]
- kind: shelving_unit
  shape: box
  position: [16.5178, 12.0135]
  yaw: 3.1416
  size: [1.0921, 3.2122]
- kind: shelving_unit
  shape: box
  position: [16.5178, 16.0912]
  yaw: 3.1416
  size: [1.0921, 4.9431]
- kind: shelving_unit
  shape: box
  position: [16.5178, 20.4502]
  yaw: 3.1416
  size: [1.0921, 3.7748]
- kind: shelving_unit
  shape: box
  position: [16.5178, 24.9588]
  yaw: 3.1416
  size: [1.0921, 1.9932]
- kind: shelving_unit
  shape: box
  position: [13.9251, 6.6328]
  yaw: 3.1416
  size: [1.0921, 3.352]
- kind: shelving_unit
  shape: box
  position: [13.9251, 9.8114]
  yaw: 3.1416
  size: [1.0921, 3.0053]
- kind: shelving_unit
  shape: box
  position: [13.9251, 12.9004]
  yaw: 3.1416
  size: [1.0921, 3.1726]
- kind: shelving_unit
  shape: box
  position: [13.9251, 16.8874]
  yaw: 3.1416
  size: [1.0921, 4.8014]
- kind: shelving_unit
  shape: box
  position: [13.9251, 21.8978]
  yaw: 3.1416
  size: [1.0921, 5.2196]
- kind: shelving_unit
  shape: box
  position: [11.3324, 6.8917]
  yaw: 3.1416
  size: [1.0921, 3.8699]
- kind: shelving_unit
  shape: box
  position: [11.3324, 11.3974]
  yaw: 3.1416
  size: [1.0921, 5.1415]
- kind: shelving_unit
  shape: box
  position: [11.3324, 16.0558]
  yaw: 3.1416
  size: [1.0921, 4.1753]
- kind: shelving_unit
  shape: box
  position: [11.3324, 20.1231]
  yaw: 3.1416
  size: [1.0921, 3.9595]
- kind: shelving_unit
  shape: box
  position: [11.3324, 24.8181]
  yaw: 3.1416
  size: [1.0921, 2.2745]
- kind: shelving_unit
  shape: box
  position: [8.7396, 7.8176]
  yaw: 3.1416
  size: [1.0921, 5.7217]
- kind: shelving_unit
  shape: box
  position: [8.7396, 12.4086]
  yaw: 3.1416
  size: [1.0921, 3.4603]
- kind: shelving_unit
  shape: box
  position: [8.7396, 16.8408]
  yaw: 3.1416
  size: [1.0921, 5.404]
- kind: shelving_unit
  shape: box
  position: [8.7396, 21.9081]
  yaw: 3.1416
  size: [1.0921, 4.7307]
- kind: shelving_unit
  shape: box
  position: [6.1469, 6.9414]
  yaw: 3.1416
  size: [1.0921, 3.9692]
- kind: shelving_unit
  shape: box
  position: [6.1469, 11.328]
  yaw: 3.1416
  size: [1.0921, 4.804]
- kind: shelving_unit
  shape: box
  position: [6.1469, 15.7032]
  yaw: 3.1416
  size: [1.0921, 3.9465]
- kind: shelving_unit
  shape: box
  position: [6.1469, 19.9892]
  yaw: 3.1416
  size: [1.0921, 4.6255]
- kind: shelving_unit
  shape: box
  position: [6.1469, 24.0839]
  yaw: 3.1416
  size: [1.0921, 3.5637]
- kind: shelving_unit
  shape: box
  position: [3.5542, 7.8404]
  yaw: 3.1416
  size: [1.0921, 5.7672]
- kind: shelving_unit
  shape: box
  position: [3.5542, 12.7104]
  yaw: 3.1416
  size: [1.0921, 3.9729]
- kind: shelving_unit
  shape: box
  position: [3.5542, 17.2982]
  yaw: 3.1416
  size: [1.0921, 5.2026]
- kind: shelving_unit
  shape: box
  position: [3.5542, 22.8211]
  yaw: 3.1416
  size: [1.0921, 5.8432]
speed_zones: []
people:
- route:
  - [10.0724, 12.0665]
  - [10.0724, 16.9692]
  speed: 1.058
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.7422, 9.0942]
  - [12.7422, 16.8045]
  speed: 0.91
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [9.9292, 6.5933]
  - [9.9292, 15.6271]
  speed: 1.047
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.4799, 21.4096]
  - [12.4799, 25.3554]
  speed: 0.657
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.6222, 14.4432]
  - [12.6222, 23.3562]
  speed: 0.456
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [7.6414, 17.0001]
  - [7.6414, 23.2949]
  speed: 0.428
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.5631, 2.5457]
  - [2.627, 2.5457]
  speed: 1.049
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.7897, 5.0958]
  - [12.7897, 10.4962]
  speed: 0.853
  radius: 0.25
  behaviour: reactive
  loop: false
