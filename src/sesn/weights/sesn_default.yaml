weights: sesn_default.pt
method: sesn
command: sesn train --config factory-teacher-people --seed 1 --out /work/runs/scratch-box-s1 --shield
  box --max-minutes 110
seed: 1
resumes: 0
git_commit: 8ac92f997fff086b8b006eaa1ade9c8186c84c29
sesn_version: 0.1.0
wall_time_s: 6053.5
env_steps: 900000
episodes: 2087
updates: 111251
train_sr100: 0.71
checkpoint_shipped: snapshots/policy_000900000.pt
waypoints:
  cell: 0.2
  margin: 8.0
  lookahead: 3.0
  sight: true
  replan_every: 10
  inflate: 0.25
  near: 0.6
  soft: 0.8
  soft_cost: 2.0
  hit: 3
  miss: 1
  occupied: 3
  top: 9
  reach: 20.0
  fill: 0.0
  person_radius: 0.5
  hysteresis: 0.0
  unknown_cost: 0.0
  wall_extend: 20.0
  wall_min: 2.0
  wall_hole: 0.6
  stall_patience: 30
  stall_slow: 0.05
  stall_steps: 20
  stall_speed: 0.5
note: 'Seed 1 of three runs of the same command (seeds 0, 1, 2) trained side by side on the 2 shared cores;
  the snapshot (the last three of each run) and the seed were chosen on the validation suite with the
  planner of What was tried 31 (validation SR 100 %, the highest of the three seeds'' selected snapshots),
  not on the test maps. Driven through the box safety filter it was trained through and with the waypoint
  planner (recorded in the file). Suite results: docs/generalisation/README.md (at shipping, the suites
  block below); with the filter of What was tried 36 (people kept from the footprint): docs/generalisation/box-people-runs/README.md;
  with the current filter (What was tried 40, the box escape rules): docs/generalisation/shipped/README.md.'
wall_time_note: wall_time_s, env_steps, episodes and updates are the run's counters when the shipped checkpoint
  was written
full_run:
  env_steps: 1000000
  episodes: 2312
  updates: 123751
  wall_time_s: 6564.583232961
  train_sr100: 0.81
selection: null
suites:
  rule: max validation-suite mean SR, then min mean CR, then the later snapshot
  selected: /work/runs/scratch-box-s1/snapshots/policy_000900000.pt
  episodes_per_map: 100
  validation_episodes_per_map: 10
  selection:
  - path: /work/runs/scratch-box-s1/snapshots/policy_000800000.pt
    val_sr: 0.9875
    val_cr: 0.0125
  - path: /work/runs/scratch-box-s1/snapshots/policy_000900000.pt
    val_sr: 1.0
    val_cr: 0.0
  - path: /work/runs/scratch-box-s1/snapshots/policy_001000000.pt
    val_sr: 0.9975
    val_cr: 0.0025
  test:
    open:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 39.80460000000001
      ap: 28.741826785083678
      ac: 0.15253832196521164
      path_ratio: 0.9691811643530018
      n: 500
    shelving:
      sr: 0.666
      cr: 0.14
      tr: 0.194
      at: 62.73873873873874
      ap: 34.50485481707716
      ac: 0.3732914686315539
      path_ratio: 1.300158619932653
      n: 500
    doorways:
      sr: 0.8
      cr: 0.026
      tr: 0.174
      at: 51.857000000000006
      ap: 36.608900188765745
      ac: 0.18399663085103202
      path_ratio: 0.9717731133884502
      n: 500
    gap:
      sr: 0.88
      cr: 0.0
      tr: 0.12
      at: 32.59318181818182
      ap: 22.888631471873804
      ac: 0.2488243077658589
      path_ratio: 0.9609589476233003
      n: 500
    pocket:
      sr: 0.952
      cr: 0.0
      tr: 0.048
      at: 31.67415966386555
      ap: 21.834615440914494
      ac: 0.3239082588595279
      path_ratio: 1.0555811215634707
      n: 500
    long_haul:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 93.5736
      ap: 68.06849856655009
      ac: 0.1108921026190116
      path_ratio: 0.9822410624645906
      n: 500
    crowd:
      sr: 0.968
      cr: 0.032
      tr: 0.0
      at: 36.58884297520661
      ap: 24.424973048069344
      ac: 0.29334010241979525
      path_ratio: 0.9983690591178378
      n: 500
    mean:
      sr: 0.8951428571428571
      cr: 0.028285714285714286
      tr: 0.07657142857142858
      at: 49.83287474228467
      ap: 33.86747147404776
      ac: 0.24097017044457014
      path_ratio: 1.0340375840633294
      n: 3500
      min_group_sr: 0.666
  paper:
    simple:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 58.599000000000004
      ap: 42.149695272924326
      ac: 0.12936484327223283
      path_ratio: 0.950845745856862
      n: 100
    simple (random tasks):
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 25.527
      ap: 18.47038307689317
      ac: 0.19246616185145057
      path_ratio: 0.979027953313776
      n: 100
    difficult:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 65.543
      ap: 42.65831167923702
      ac: 0.22258890799715528
      path_ratio: 0.9623195119916798
      n: 100
    difficult (random tasks):
      sr: 0.99
      cr: 0.01
      tr: 0.0
      at: 29.357575757575763
      ap: 19.726635353050618
      ac: 0.24983825759418354
      path_ratio: 0.9852824417293378
      n: 100
    mean:
      sr: 0.9975
      cr: 0.0025
      tr: 0.0
      at: 44.756643939393946
      ap: 30.751256345526286
      ac: 0.19856454267875556
      path_ratio: 0.9693689132229139
      n: 400
      min_group_sr: 0.99
evaluation:
  command: sesn evaluate sesn_default.pt --map MAP --episodes 100 --preference 0.55,0.35,0.1
  episodes: 100
  git_commit: be0fd3eb5cabd4e4393f4609b139c943f94364a1
  preference:
  - 0.55
  - 0.35
  - 0.1
  results:
    simple:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 58.861000000000004
      at_std: 1.4899593954198886
      ap: 42.14426219909758
      ap_std: 0.12415568845317261
      ac: 0.12732231062351795
      ac_std: 0.020700087937303387
    difficult:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 65.298
      at_std: 3.293781413512439
      ap: 42.62653202182864
      ap_std: 0.4411598783276649
      ac: 0.21902143571020058
      ac_std: 0.0371107348257944
  table: '| map | preference | SR | CR | TR | AT s (std) | AP m (std) | AC rad/m (std) | clearance people
    m | clearance obstacles m | comfort time % | speed m/s | zone violations % | jerk |

    |---|---|---|---|---|---|---|---|---|---|---|---|---|---|

    | simple | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 58.86 (1.49) | 42.14 (0.12) | 0.13 (0.02) | 0.66
    (0.42) | 0.32 (0.03) | 3.3 (4.7) | 0.72 (0.02) | 11.0 (1.1) | 0.057 (0.005) |

    | difficult | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 65.30 (3.29) | 42.63 (0.44) | 0.22 (0.04) | 0.41
    (0.15) | 0.22 (0.05) | 6.3 (4.4) | 0.65 (0.03) | 16.8 (2.3) | 0.086 (0.008) |'
config:
  env:
    scenario: training
    num_envs: 8
    preference_sampling: mixed
    reward_params:
      success_bonus: 100.0
      collision_penalty: -100.0
      terminal_on_all_objectives: true
      comfort: people
      d_w: 0.6
      progress: geodesic
      proximity: footprint
    reward_scale: 1.0
    random_start_yaw: true
    layouts:
    - open
    - shelving
    - doorways
    - gap
    - pocket
    - long_haul
    - crowd
    - training
    layout_pool: 500
    layout_weights:
      doorways: 2.0
      gap: 2.0
      shelving: 2.0
      pocket: 1.5
      long_haul: 0.5
      training: 0.5
    own_task_share: 0.3
    detour_share: 0.5
    baseline_preference:
    - 0.5
    - 0.4
    - 0.1
    lidar_range: 10.0
    time_limit: 3.0
  td3:
    network:
      hidden:
      - 128
      - 128
      scan_features: 32
      scan_pool: 4
      scan_open: true
      diff_scale: 10.0
      use_preference: true
      use_history: false
      use_people: true
    gamma: 0.99
    lr_actor: 0.0003
    lr_critic: 0.0003
    tau: 0.01
    target_noise: 0.2
    noise_clip: 0.5
    actor_update_every: 2
    actor_target_every: 2
    critic_target_every: 2
    grad_clip: 0.0
    n_critics: 2
    critic: scalar
  ddpg:
    network:
      hidden:
      - 128
      - 128
      scan_features: 32
      scan_pool: 4
      scan_open: false
      diff_scale: 10.0
      use_preference: false
      use_history: false
      use_people: false
    gamma: 0.99
    lr_actor: 0.0003
    lr_critic: 0.0003
    tau: 0.01
    target_noise: 0.0
    noise_clip: 0.0
    actor_update_every: 1
    actor_target_every: 1
    critic_target_every: 1
    grad_clip: 0.0
    n_critics: 1
    critic: scalar
  curriculum:
    window: 10
    successes: 8
    final_radius: 10.0
    candidates: 10
    tests: 3
    d_min: 5.0
    d_max: 10.0
    theta_max: 0.7853981633974483
    clearance: 0.6
    clusters: 3
    initial_goal_distance: 5.0
    max_draws: 200
    replay_visited: false
    replay_fraction: 0.0
    max_stage_episodes: 0
  run:
    total_env_steps: 1000000
    max_episodes: 0
    max_minutes: 110.0
    random_steps: 10000
    learning_starts: 10000
    updates_per_step: 0.125
    batch_size: 256
    buffer_capacity: 1000000
    exploration_noise: 0.2
    relabel_fraction: 0.5
    checkpoint_minutes: 10.0
    save_buffer: true
    log_every_steps: 10000
    snapshot_every_steps: 100000
    torch_threads: 1
    teacher_weight: 1.0
    teacher_share: 0.3
    teacher_steps: 600000
    teacher_floor: 0.1
    shield: true
    shield_shape: box
    teacher_style: true
