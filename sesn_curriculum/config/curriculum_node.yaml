# Parameters of sesn_curriculum/curriculum_node (Algorithm 1 / Sec. 4.4). Load with
#   curriculum_node --ros-args --params-file <this file>  (ros2 run sesn_curriculum curriculum_node ...)
curriculum_node:
  ros__parameters:
    scenario: training         # map of the curriculum: start corner -> final target (its goal)
    checkpoint: ""             # policy tested on candidates, re-read when the file changes; "" = shipped
    seed: 0                    # seeds candidate draws and test rollouts
    candidates: 10             # K candidates per stage
    tests: 3                   # M test rollouts per candidate and on the current goal
    test_envs: 8               # worlds of the vectorised test env
    window: 10                 # the trigger looks at the last `window` episodes on the current goal
    successes: 8               # ... and needs this many successes
    drive_sim: false           # also call /reset_episode with the next goal after each episode
