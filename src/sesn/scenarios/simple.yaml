name: simple
description: 'Test map (Sec. 5.2): 25 x 40 m, 10 static obstacles, 5 walking people.'
seed: 2
bounds: [0.0, 0.0, 25.0, 40.0]
robot:
  start: [3.0, 1.5, 1.5708]
  goal: [22.0, 38.5]
  step_limit: 1500
walls: []
obstacles:
- kind: pillar
  shape: circle
  position: [6.5403, 11.9396]
  radius: 0.34
- kind: shelving_unit
  shape: box
  position: [18.214, 7.516]
  yaw: 0.0
  size: [3.5499, 1.063]
- kind: stacked_goods
  shape: box
  position: [14.0566, 6.0025]
  yaw: 0.9946
  size: [1.2537, 1.2455]
- kind: shelving_unit
  shape: box
  position: [17.0766, 15.665]
  yaw: 1.5708
  size: [3.6919, 1.0044]
- kind: stacked_goods
  shape: box
  position: [22.2802, 31.0226]
  yaw: 1.0898
  size: [1.2825, 1.0535]
- kind: stationary_person
  shape: circle
  position: [2.6136, 8.0763]
  radius: 0.25
- kind: machine
  shape: box
  position: [16.9953, 33.9695]
  yaw: 0.0
  size: [2.0166, 1.6748]
- kind: stationary_person
  shape: circle
  position: [21.5529, 17.5274]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [4.9042, 6.8711]
  yaw: 1.5708
  size: [4.2076, 0.8451]
- kind: pillar
  shape: circle
  position: [12.6004, 37.4937]
  radius: 0.3362
speed_zones:
- name: crossing
  v_max: 0.5
  polygon:
  - [8.0, 18.0]
  - [17.0, 18.0]
  - [17.0, 22.0]
  - [8.0, 22.0]
people:
- route:
  - [4.9443, 4.2672]
  - [12.9584, 4.7131]
  - [23.8017, 4.3289]
  speed: 0.95
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.7631, 13.0947]
  - [10.9302, 13.3466]
  - [23.2989, 13.3605]
  speed: 0.991
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.8651, 19.7655]
  - [13.7876, 20.6744]
  - [21.0616, 22.9368]
  speed: 0.747
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.5767, 21.6545]
  - [14.7738, 30.5425]
  speed: 0.702
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [1.8613, 36.8615]
  - [11.6126, 36.3295]
  - [23.1134, 35.3253]
  speed: 0.979
  radius: 0.25
  behaviour: reactive
  loop: false
