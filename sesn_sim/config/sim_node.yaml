# Parameters of sesn_sim/sim_node (DESIGN.md section 4). Load with
#   sim_node --ros-args --params-file <this file>      (ros2 run sesn_sim sim_node --ros-args ...)
sim_node:
  ros__parameters:
    scenario: difficult        # shipped name (empty, simple, difficult, training) or a YAML path
    mode: lockstep             # lockstep: one world step per /cmd_vel; rate: wall-clock timer
    real_time_factor: 1.0      # rate mode: the timer runs at 10 Hz times this, (0, 100]
    seed: 0                    # seeds the sequence of episode seeds (a seeded run repeats)
    wait_for_goal: true        # hold at the start pose until /goal_pose or /reset_episode
    cmd_timeout: 0.5           # rate mode: a command older than this (s, wall) counts as zero
    kick_period: 1.0           # lockstep: re-send the observation after this long without a command (s)
    markers_every: 5           # publish /world_markers every N steps (0: never)
    preference: [0.55, 0.35, 0.10]  # w reported on /episode until /preference says otherwise
