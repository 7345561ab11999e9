name: validation-shelving-3
description: Procedural shelving layout (width=25.83, length=20.88, aisle=2.07, rack_depth=1.22,
  people=3).
seed: 20001003
bounds: [0.0, 0.0, 20.8754, 25.8346]
robot:
  start: [2.7476, 14.0431, -0.0228]
  goal: [16.6244, 20.5084]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [6.3548, 2.4146]
  yaw: 1.5708
  size: [1.2203, 3.4916]
- kind: shelving_unit
  shape: box
  position: [10.4245, 2.4146]
  yaw: 1.5708
  size: [1.2203, 4.648]
- kind: shelving_unit
  shape: box
  position: [14.9838, 2.4146]
  yaw: 1.5708
  size: [1.2203, 4.4705]
- kind: shelving_unit
  shape: box
  position: [17.9782, 2.4146]
  yaw: 1.5708
  size: [1.2203, 1.5184]
- kind: shelving_unit
  shape: box
  position: [7.2554, 5.7044]
  yaw: 1.5708
  size: [1.2203, 5.2928]
- kind: shelving_unit
  shape: box
  position: [12.8097, 5.7044]
  yaw: 1.5708
  size: [1.2203, 5.8159]
- kind: shelving_unit
  shape: box
  position: [17.2275, 5.7044]
  yaw: 1.5708
  size: [1.2203, 3.0197]
- kind: shelving_unit
  shape: box
  position: [7.4252, 8.9942]
  yaw: 1.5708
  size: [1.2203, 5.6325]
- kind: shelving_unit
  shape: box
  position: [12.5138, 8.9942]
  yaw: 1.5708
  size: [1.2203, 4.5445]
- kind: shelving_unit
  shape: box
  position: [17.4694, 8.9942]
  yaw: 1.5708
  size: [1.2203, 2.5358]
- kind: shelving_unit
  shape: box
  position: [7.5955, 12.284]
  yaw: 1.5708
  size: [1.2203, 5.973]
- kind: shelving_unit
  shape: box
  position: [13.3919, 12.284]
  yaw: 1.5708
  size: [1.2203, 5.6199]
- kind: shelving_unit
  shape: box
  position: [18.44, 12.284]
  yaw: 1.5708
  size: [1.2203, 0.5947]
- kind: shelving_unit
  shape: box
  position: [6.2813, 15.5738]
  yaw: 1.5708
  size: [1.2203, 3.3446]
- kind: shelving_unit
  shape: box
  position: [12.321, 15.5738]
  yaw: 1.5708
  size: [1.2203, 5.0446]
- kind: shelving_unit
  shape: box
  position: [16.6275, 15.5738]
  yaw: 1.5708
  size: [1.2203, 3.5683]
- kind: shelving_unit
  shape: box
  position: [6.5488, 18.8635]
  yaw: 1.5708
  size: [1.2203, 3.8796]
- kind: shelving_unit
  shape: box
  position: [10.8921, 18.8635]
  yaw: 1.5708
  size: [1.2203, 4.807]
- kind: shelving_unit
  shape: box
  position: [15.8667, 18.8635]
  yaw: 1.5708
  size: [1.2203, 5.1422]
- kind: shelving_unit
  shape: box
  position: [7.0003, 22.1533]
  yaw: 1.5708
  size: [1.2203, 4.7827]
- kind: shelving_unit
  shape: box
  position: [11.611, 22.1533]
  yaw: 1.5708
  size: [1.2203, 4.4388]
- kind: shelving_unit
  shape: box
  position: [16.2839, 22.1533]
  yaw: 1.5708
  size: [1.2203, 4.9069]
speed_zones: []
people:
- route:
  - [2.9212, 2.6516]
  - [2.9212, 22.9515]
  speed: 0.716
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [3.0917, 2.5604]
  - [3.0917, 24.7139]
  speed: 0.479
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [5.0925, 10.5663]
  - [9.0691, 10.5663]
  speed: 0.465
  radius: 0.25
  behaviour: reactive
  loop: false
