# factory-range.yaml plus a map-aware teacher during training (docs/learning.md, What was
# tried 21). Ten sessions of reward, sensor and network changes left the family runs at 62-74 %
# test SR: TD3 from its own exploration rarely finds the way out of a dead-end aisle or through
# the third door in 1M steps. The GeodesicTeacher (sesn.world.expert) steers down the geodesic
# field to the goal, which the env already computes for r_g; it scores 86-100 % per layout kind
# on the validation worlds. The learner never sees the map: the actor loss adds an imitation
# term of the teacher's action in each stored state (TD3+BC's scaling), and a share of the
# episodes is driven by the teacher so the critic sees passages taken; both fade out linearly
# over the run, so the last snapshots are the learner's own (and w can shape the style).
extends: factory-range
run:
  teacher_weight: 1.0              # departure: imitation of the teacher (paper: none) ...
  teacher_share: 0.3               # ... and 30 % of the episodes driven by it ...
  teacher_steps: 1000000           # ... both falling linearly to 0 at 1M env steps
