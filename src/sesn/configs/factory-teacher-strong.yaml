# factory-teacher-style.yaml with the teacher held at 0.4 instead of 0.1 (docs/learning.md, What
# was tried 23). With the floor at 0.1 the learner's test CR stayed at 16-25 % although the
# teacher it imitates collides in 2 % of the validation episodes: the imitation term was too
# weak to carry the teacher's caution. teacher_weight x floor = 0.4 is TD3+BC's alpha = 2.5
# (actor loss -Q / (alpha mean|Q|) + mse, i.e. mse weighted 1 / alpha against the Q term), the
# value that paper found to balance imitation and improvement; a tenth of it is alpha = 10.
# The floor also keeps 12 % of the episodes teacher-driven.
extends: factory-teacher-style
run:
  teacher_floor: 0.4               # departure: 40 % of teacher_weight and teacher_share from 600k
