weights: sesn_default.pt
method: sesn
command: sesn train --method sesn --config fast --seed 1 --out runs/sesn-fast-seed1 --no-progress
seed: 1
resumes: 0
git_commit: 53ffa472739e8b9d4f327043f7dd3774d86a7ee2
sesn_version: 0.1.0
wall_time_s: 529.0
env_steps: 350000
episodes: 531
updates: 42501
train_sr100: 0.87
checkpoint_shipped: snapshots/policy_000350000.pt
note: Trained side by side with seed 0 (same command, --seed 0) on the 2 shared cores, so each run had
  about one core; the shipped checkpoint was selected among both runs' snapshots on validation maps (see
  selection), not on the test maps.
wall_time_note: wall_time_s, env_steps, episodes and updates are the run's counters when the shipped checkpoint
  was written
full_run:
  env_steps: 500000
  episodes: 733
  updates: 61251
  wall_time_s: 748.7441260300002
  train_sr100: 0.92
selection:
  rule: max validation SR, then min CR, then later snapshot
  validation_seeds:
  - 1001
  - 1002
  episodes_per_map: 20
  preference:
  - 0.55
  - 0.35
  - 0.1
  best:
    path: runs/sesn-fast-seed1/snapshots/policy_000350000.pt
    val_sr: 1.0
    val_cr: 0.0
    env_steps: 350000
  rows:
  - path: runs/sesn-fast-seed0/snapshots/policy_000050000.pt
    val_sr: 0.9
    val_cr: 0.1
    env_steps: 50000
  - path: runs/sesn-fast-seed0/snapshots/policy_000100000.pt
    val_sr: 0.925
    val_cr: 0.075
    env_steps: 100000
  - path: runs/sesn-fast-seed0/snapshots/policy_000150000.pt
    val_sr: 0.9
    val_cr: 0.075
    env_steps: 150000
  - path: runs/sesn-fast-seed0/snapshots/policy_000200000.pt
    val_sr: 1.0
    val_cr: 0.0
    env_steps: 200000
  - path: runs/sesn-fast-seed0/snapshots/policy_000250000.pt
    val_sr: 0.175
    val_cr: 0.825
    env_steps: 250000
  - path: runs/sesn-fast-seed0/snapshots/policy_000300000.pt
    val_sr: 0.175
    val_cr: 0.825
    env_steps: 300000
  - path: runs/sesn-fast-seed0/snapshots/policy_000350000.pt
    val_sr: 0.925
    val_cr: 0.075
    env_steps: 350000
  - path: runs/sesn-fast-seed0/snapshots/policy_000400000.pt
    val_sr: 0.0
    val_cr: 1.0
    env_steps: 400000
  - path: runs/sesn-fast-seed0/snapshots/policy_000450000.pt
    val_sr: 0.0
    val_cr: 1.0
    env_steps: 450000
  - path: runs/sesn-fast-seed0/snapshots/policy_000500000.pt
    val_sr: 0.875
    val_cr: 0.125
    env_steps: 500000
  - path: runs/sesn-fast-seed0/policy.pt
    val_sr: 0.875
    val_cr: 0.125
    env_steps: 500000
  - path: runs/sesn-fast-seed1/snapshots/policy_000050000.pt
    val_sr: 1.0
    val_cr: 0.0
    env_steps: 50000
  - path: runs/sesn-fast-seed1/snapshots/policy_000100000.pt
    val_sr: 0.0
    val_cr: 0.1
    env_steps: 100000
  - path: runs/sesn-fast-seed1/snapshots/policy_000150000.pt
    val_sr: 0.975
    val_cr: 0.025
    env_steps: 150000
  - path: runs/sesn-fast-seed1/snapshots/policy_000200000.pt
    val_sr: 0.9
    val_cr: 0.1
    env_steps: 200000
  - path: runs/sesn-fast-seed1/snapshots/policy_000250000.pt
    val_sr: 0.8
    val_cr: 0.175
    env_steps: 250000
  - path: runs/sesn-fast-seed1/snapshots/policy_000300000.pt
    val_sr: 1.0
    val_cr: 0.0
    env_steps: 300000
  - path: runs/sesn-fast-seed1/snapshots/policy_000350000.pt
    val_sr: 1.0
    val_cr: 0.0
    env_steps: 350000
  - path: runs/sesn-fast-seed1/snapshots/policy_000400000.pt
    val_sr: 0.95
    val_cr: 0.05
    env_steps: 400000
  - path: runs/sesn-fast-seed1/snapshots/policy_000450000.pt
    val_sr: 0.875
    val_cr: 0.125
    env_steps: 450000
  - path: runs/sesn-fast-seed1/snapshots/policy_000500000.pt
    val_sr: 0.925
    val_cr: 0.075
    env_steps: 500000
  - path: runs/sesn-fast-seed1/policy.pt
    val_sr: 0.925
    val_cr: 0.075
    env_steps: 500000
evaluation:
  command: sesn evaluate sesn_default.pt --map MAP --episodes 100 --preference 0.55,0.35,0.1
  episodes: 100
  git_commit: 240c96201bd7ad6cda71002093f974945dbb2515
  preference:
  - 0.55
  - 0.35
  - 0.1
  results:
    simple:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 61.716
      at_std: 1.3803419866105648
      ap: 53.560799332377336
      ap_std: 0.5799292596499792
      ac: 0.13129969713649328
      ac_std: 0.016044839868119592
    difficult:
      sr: 1.0
      cr: 0.0
      tr: 0.0
      at: 69.78800000000001
      at_std: 0.8565372146030787
      ap: 56.22463116225938
      ap_std: 0.18402510483040674
      ac: 0.18354170204064776
      ac_std: 0.007039842344186972
  table: '| map | preference | SR | CR | TR | AT s (std) | AP m (std) | AC rad/m (std) |

    |---|---|---|---|---|---|---|---|

    | simple | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 61.72 (1.38) | 53.56 (0.58) | 0.13 (0.02) |

    | difficult | [0.55, 0.35, 0.10] | 100% | 0% | 0% | 69.79 (0.86) | 56.22 (0.18) | 0.18 (0.01) |'
config:
  env:
    scenario: training
    num_envs: 8
    preference_sampling: paper
    reward_params:
      success_bonus: 100.0
      collision_penalty: -100.0
    reward_scale: 1.0
    random_start_yaw: true
  td3:
    network:
      hidden:
      - 128
      - 128
      scan_features: 32
      scan_pool: 4
      diff_scale: 10.0
      use_preference: true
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
  ddpg:
    network:
      hidden:
      - 128
      - 128
      scan_features: 32
      scan_pool: 4
      diff_scale: 10.0
      use_preference: false
    gamma: 0.99
    lr_actor: 0.0003
    lr_critic: 0.0003
    tau: 0.01
    grad_clip: 0.0
  curriculum:
    window: 10
    successes: 8
    final_radius: 10.0
    candidates: 10
    tests: 3
    d_min: 5.0
    d_max: 10.0
    theta_max: 0.7853981633974483
    clearance: 1.0
    clusters: 3
    initial_goal_distance: 5.0
    max_draws: 200
    replay_visited: true
    replay_fraction: 0.25
    max_stage_episodes: 80
  run:
    total_env_steps: 500000
    max_episodes: 0
    max_minutes: 0.0
    random_steps: 10000
    learning_starts: 10000
    updates_per_step: 0.125
    batch_size: 256
    buffer_capacity: 500000
    exploration_noise: 0.2
    relabel_fraction: 0.5
    checkpoint_minutes: 10.0
    save_buffer: true
    log_every_steps: 10000
    snapshot_every_steps: 50000
    torch_threads: 1
