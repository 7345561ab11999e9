weights: sesn_default.pt
method: sesn
command: sesn train --config factory-teacher-people --seed 1 --out /work/runs/scratch-box-s1 --shield
  box --max-minutes 110
seed: 1
resumes: 0
git_commit: 8ac92f997fff086b8b006eaa1ade9c8186c84c29
sesn_version: 0.1.0
wall_time_s: 6564.6
env_steps: 1000000
episodes: 2312
updates: 123751
train_sr100: 0.81
checkpoint_shipped: snapshots/policy_001000000.pt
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
  stall_patience: 30
  stall_slow: 0.05
  stall_steps: 20
  stall_speed: 0.5
note: 'Seed 1 of three runs of the same command (seeds 0, 1, 2) trained side by side on the 2 shared cores;
  the snapshot (the last three of each run) and the seed were chosen on the validation suite (validation
  SR 99.8 %, the highest of the three seeds'' selected snapshots), not on the test maps. Driven through
  the box safety filter it was trained through and with the waypoint planner (recorded in the file). Suite
  results: docs/generalisation/README.md.'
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
  selected: /work/runs/scratch-box-s1/snapshots/policy_001000000.pt
  episodes_per_map: 100
  validation_episodes_per_map: 10
  selection:
  - path: /work/runs/scratch-box-s1/snapshots/policy_000800000.pt
    val_sr: 0.995
    val_cr: 0.005
  - path: /work/runs/scratch-box-s1/snapshots/policy_000900000.pt
    val_sr: 0.995
    val_cr: 0.005
  - path: /work/runs/scratch-box-s1/snapshots/policy_001000000.pt
    val_sr: 0.9975
    val_cr: 0.0025
  test:
    open:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 40.693400000000004
      ap: 28.798670865500036
      ac: 0.1593065126706252
      path_ratio: 0.971501706207858
      n: 500
    shelving:
      sr: 0.746
      cr: 0.118
      tr: 0.136
      at: 63.58364611260054
      ap: 33.00091913426348
      ac: 0.4009592276804584
      path_ratio: 1.241216424788082
      n: 500
    doorways:
      sr: 0.8
      cr: 0.002
      tr: 0.198
      at: 53.35925
      ap: 36.67117380443414
      ac: 0.18892111542399795
      path_ratio: 0.9733666807987809
      n: 500
    gap:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 33.450399999999995
      ap: 22.867278405695256
      ac: 0.26165343812742037
      path_ratio: 0.9683497451958781
      n: 500
    pocket:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 31.9848
      ap: 21.840836080147973
      ac: 0.318794562430969
      path_ratio: 1.0580767422722341
      n: 500
    long_haul:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 93.7274
      ap: 68.24852697944013
      ac: 0.11889282678740963
      path_ratio: 0.9848205676834132
      n: 500
    crowd:
      sr: 0.97
      cr: 0.03
      tr: 0.0
      at: 37.01546391752577
      ap: 23.92700757250334
      ac: 0.31084668513722663
      path_ratio: 0.9780155107592979
      n: 500
    mean:
      sr: 0.9308571428571428
      cr: 0.02142857142857143
      tr: 0.047714285714285716
      at: 50.544908575732336
      ap: 33.622058977426335
      ac: 0.25133919546544387
      path_ratio: 1.0250496253865062
      n: 3500
      min_group_sr: 0.746
  paper:
    simple:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 58.956
      ap: 42.230527840536716
      ac: 0.14117087068287776
      path_ratio: 0.9526692300491736
      n: 100
    simple (random tasks):
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 25.844
      ap: 18.466317283733954
      ac: 0.2038775647460662
      path_ratio: 0.9780493055089216
      n: 100
    difficult:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 67.283
      ap: 42.62368525999792
      ac: 0.23722172566528824
      path_ratio: 0.9615383821824475
      n: 100
    difficult (random tasks):
      sr: 0.99
      cr: 0.01
      tr: 0.0
      at: 29.95454545454546
      ap: 19.778178060487985
      ac: 0.25649597290364945
      path_ratio: 0.9879599851651997
      n: 100
    mean:
      sr: 0.9975
      cr: 0.0025
      tr: 0.0
      at: 45.509386363636374
      ap: 30.774677111189142
      ac: 0.2096915334994704
      path_ratio: 0.9700542257264356
      n: 400
      min_group_sr: 0.99
evaluation:
  command: sesn evaluate sesn_default.pt --map MAP --episodes 100 --preference 0.55,0.35,0.1
  episodes: 100
  git_commit: a860109cc386dff31e6b6a0629c8c3122285f99f
  preference:
  - 0.55
  - 0.35
  - 0.1
  results:
    simple:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 59.18900000000001
      at_std: 1.8192798025592436
      ap: 42.229086901031934
      ap_std: 0.1274029423894399
      ac: 0.14375996632935226
      ac_std: 0.026330574518082506
    difficult:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 67.58800000000001
      at_std: 3.5842232073351683
      ap: 42.69406098987871
      ap_std: 0.5332314199786292
      ac: 0.24029533394938088
      ac_std: 0.032706140529992295
  table: '| map | preference | SR | CR | TR | AT s (std) | AP m (std) | AC rad/m (std) | clearance people
    m | clearance obstacles m | comfort time % | speed m/s | zone violations % | jerk |

    |---|---|---|---|---|---|---|---|---|---|---|---|---|---|

    | simple | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 59.19 (1.82) | 42.23 (0.13) | 0.14 (0.03) | 0.67
    (0.40) | 0.35 (0.04) | 2.7 (3.2) | 0.71 (0.02) | 10.8 (1.1) | 0.061 (0.007) |

    | difficult | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 67.59 (3.58) | 42.69 (0.53) | 0.24 (0.03) | 0.40
    (0.13) | 0.31 (0.06) | 6.6 (3.8) | 0.63 (0.03) | 16.2 (2.1) | 0.089 (0.006) |'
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
