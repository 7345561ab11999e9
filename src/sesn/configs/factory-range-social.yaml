# factory-range.yaml plus a speed cost near people in r_s (reward_params.people_speed_cost,
# docs/learning.md, What was tried 17): w changed little in how the range runs drive (item 15:
# 1 m/s under every w), because nothing in r_s is worse at speed; the cost -k (v/V_MAX)^2 f
# within d_p of a person makes the best speed there depend on w (v* = sqrt(w_e / (k w_s f)):
# with k = 2 and a person 0.35 m away, 0.25 m/s at [0.8, 0.1, 0.1], 0.56 m/s at the default w,
# full speed at [0.1, 0.8, 0.1]) and gives a safety-heavy w a reason to route farther from people.
extends: factory-range
env:
  reward_params:
    people_speed_cost: 2.0         # departure: -2 (v/V_MAX)^2 f per step near people (r_s)
    d_p: 2.0                       # ... within 2 m of a person's body
