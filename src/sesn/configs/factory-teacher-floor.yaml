# factory-teacher.yaml with a floor under the teacher (docs/learning.md, What was tried 22).
# With the teacher faded to 0 at 1M steps, every seed's validation SR fell from 79-83 % at 800-
# 900k (teacher weight 0.1-0.2) to 33-66 % at 1M. Here the teacher falls faster, to a tenth of
# its weight and share at 600k, and stays there, so the last 400k steps run with a weak,
# constant pull that the snapshot choice does not have to catch at the right moment.
extends: factory-teacher
run:
  teacher_steps: 600000            # departure: fade over 600k steps ...
  teacher_floor: 0.1               # ... to 10 % of teacher_weight and teacher_share, then held
