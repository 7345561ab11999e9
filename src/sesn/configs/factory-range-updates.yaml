# factory-range.yaml with twice the gradient updates per env step (docs/learning.md, What was
# tried 19): the family runs do one update per 8 transitions (125k updates in 1M steps), a
# quarter of what TD3 usually gets, and their validation SR swings 10-15 points from one 100k
# snapshot to the next. Measured: 84 min per run against 49 min (three runs side by side),
# and no better on validation or test.
extends: factory-range
run:
  updates_per_step: 0.25           # departure: one update per 4 transitions (Table 1: 1)
