# factory-detour.yaml plus a longer LiDAR and open sectors, aimed at the doorway halls and
# aisles (docs/learning.md, What was tried 15): with the paper's 3.5 m range a doorway more than
# ~3 m along the wall is beyond every beam, and the min-pooled 8-degree sectors hide a 1.2 m
# opening seen from more than ~4 m. A 10 m range (the class of factory safety LiDARs) and the
# max-pooled scan beside the min-pooled one (network.scan_open) let the policy see where a wall
# has its door.
# factory-detour.yaml's notes: factory-footprint.yaml plus detour tasks (env.detour_share): half of the random tasks have a
# shortest path at least 1.3 times the straight line, so the episode is about the way round a
# wall through its doorway, round a shelf row or out of a pocket. In the memory runs the
# doorway, gap and shelving worlds' own tasks succeeded in 0-4 % of the training episodes after
# 500k steps (docs/learning.md, What was tried 11): the policy almost never saw the reward of a
# passage taken.
# factory-footprint.yaml's notes: factory-geodesic.yaml plus two changes aimed at the doorway and gap worlds (docs/learning.md,
# What was tried 11): r_c measures the LiDAR returns to the footprint rectangle (reward
# proximity: footprint), so a robot centred in a 1.2 m doorway is no longer charged r_c = -10
# per step, and a training episode ends after 3x the full-speed steps of its shortest path plus
# 100 (env time_limit), so that runs stuck in front of a door stop early and the next episode
# starts somewhere else (in the memory and geodesic runs, timeouts took 52-62 % of the steps).
# No pose history: the three factory-memory runs refuse openings that the three
# factory-geodesic runs drive through (sesn probe, What was tried 11).
# factory-geodesic.yaml's notes: Experiment of docs/learning.md, What was tried 7 (measured no better than factory.yaml; kept so
# the runs can be repeated): factory.yaml plus geodesic progress for r_g and more episodes on the
# doorway, gap, aisle and pocket worlds. The vector-critic run of item 7 adds `critic: vector`
# under td3.
# The procedural family on a 2-core CPU: fast.yaml's learner, trained on a fresh factory world
# every episode (sesn.world.layouts) with a random start and goal, preferences over the whole
# simplex and the comfort term measured to people only. See docs/learning.md.
# fast.yaml's notes: Chosen by measurement (docs/learning.md): the learner's gradient step (~5 ms) costs far
# more than a simulator step (~0.1 ms per world), so the config runs 8 worlds and makes one
# update per vector step (update-to-data 1/8) with small networks and mini-batches.
# Departures from Table 1 are listed in docs/learning.md; the main ones are marked below.
env:
  scenario: training               # unused when layouts are given
  num_envs: 8                      # departure: 8 worlds side by side (paper: one Gazebo world)
  preference_sampling: mixed       # departure: half the paper's range, half the whole simplex
  reward_params:
    success_bonus: 100.0           # departure: + 100 when the goal is reached
    collision_penalty: -100.0      # departure: - 100 on a collision
    terminal_on_all_objectives: true  # departure: the bonus and penalty on r_s, r_e and r_m
    comfort: people                # departure: r_c's comfort term measures people (d_s 1 m) ...
    d_w: 0.6                       # ... and anything else within 0.6 m only
    progress: geodesic             # departure: r_g differences the shortest path length
    proximity: footprint           # departure: r_c's l from the returns to the footprint
  reward_scale: 1.0
  random_start_yaw: true           # departure: random start heading each episode
  layouts: [open, shelving, doorways, gap, pocket, long_haul, crowd, training]
  layout_pool: 500                 # departure: a fresh world every episode (paper: one map)
  layout_weights: {doorways: 2.0, gap: 2.0, shelving: 2.0, pocket: 1.5, long_haul: 0.5, training: 0.5}
  own_task_share: 0.3
  time_limit: 3.0                  # departure: training episodes end at 3x the shortest time + 100
  detour_share: 0.5                # departure: half the random tasks need a detour (ratio >= 1.3)
  lidar_range: 10.0                # departure: 10 m LiDAR (paper: 3.5 m)
td3:
  network:
    hidden: [128, 128]             # departure (size not in Table 1): 2x faster than 256
    scan_features: 32
    scan_pool: 4                   # 180 beams min-pooled to 45 sectors
    scan_open: true                # departure: and max-pooled (the sector's farthest return)
    diff_scale: 10.0
    use_preference: true
  gamma: 0.99
  lr_actor: 0.0003
  lr_critic: 0.0003
  tau: 0.01                        # departure: with updates every 2 steps (TD3 paper's delay)
  target_noise: 0.2
  noise_clip: 0.5
  actor_update_every: 2            # departure: Table 1's 5 / 10 target periods -> 2 / 2
  actor_target_every: 2
  critic_target_every: 2
ddpg:
  network:
    hidden: [128, 128]
    scan_features: 32
    scan_pool: 4
    diff_scale: 10.0
    use_preference: false
  gamma: 0.99
  lr_actor: 0.0003
  lr_critic: 0.0003
  tau: 0.01
curriculum:                        # ReachCurriculum (sesn.curriculum), not Algorithm 1
  window: 10
  successes: 8                     # 8 of the last 10 succeeded: reach + d_min; under 2: - d_min
  d_min: 5.0
  initial_goal_distance: 5.0       # first reach of start-goal pairs, metres
run:
  total_env_steps: 1000000
  max_episodes: 0
  max_minutes: 0.0
  random_steps: 10000
  learning_starts: 10000
  updates_per_step: 0.125          # departure: one update per 8 transitions (Table 1: 1)
  batch_size: 256                  # departure: Table 1 has 512
  buffer_capacity: 1000000         # departure: Table 1 has 1.5M
  exploration_noise: 0.2
  relabel_fraction: 0.5            # departure: half of each batch relabelled with a fresh w
  checkpoint_minutes: 10.0
  save_buffer: true
  log_every_steps: 10000
  snapshot_every_steps: 100000
  torch_threads: 1
