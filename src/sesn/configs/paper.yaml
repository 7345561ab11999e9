# The paper's Table 1 as written (Sec. 5.1). One world, one update per environment step.
# Values Table 1 does not give are marked "not in Table 1".
env:
  scenario: training
  num_envs: 1
  preference_sampling: paper       # safety ~ U[0.45, 0.55], efficiency ~ U[0.35, 0.45]
  reward_params: {}                # eqs. 13-19 only, no terminal reward (the paper gives none)
  reward_scale: 1.0
td3:
  network:
    hidden: [256, 256]             # not in Table 1
    scan_features: 64              # not in Table 1
    scan_pool: 1
    diff_scale: 10.0
    use_preference: true
  gamma: 0.99                      # Discount Factor
  lr_actor: 0.0003                 # Learning Rate for A-network
  lr_critic: 0.0003                # Learning Rate for C-network
  tau: 0.005                       # not in Table 1
  target_noise: 0.2                # Noise Scale Factor
  noise_clip: 0.5                  # not in Table 1
  actor_update_every: 5            # A-target Network Update Frequency (delayed actor)
  actor_target_every: 5            # A-target Network Update Frequency
  critic_target_every: 10          # C-target Network Update Frequency
ddpg:
  network:
    hidden: [256, 256]
    scan_features: 64
    scan_pool: 1
    diff_scale: 10.0
    use_preference: false
  gamma: 0.99
  lr_actor: 0.0003
  lr_critic: 0.0003
  tau: 0.005
curriculum:
  window: 10                       # 8 successes in 10 consecutive episodes
  successes: 8
  final_radius: 10.0
  candidates: 10                   # K, not given in the paper
  tests: 3                         # M, not given in the paper
  d_min: 5.0
  d_max: 10.0
  theta_max: 0.7853981633974483    # pi / 4
  clearance: 0.6
  max_stage_episodes: 0            # the paper has no stall guard
  replay_fraction: 0.0
  replay_visited: false
  clusters: 3
  initial_goal_distance: 5.0
run:
  total_env_steps: 0
  max_episodes: 3000               # Training Episodes (at most 1500 steps each: step_limit)
  random_steps: 10000              # not in Table 1
  learning_starts: 10000           # not in Table 1
  updates_per_step: 1.0
  batch_size: 512                  # Batch Size
  buffer_capacity: 1500000         # Memory Pool Size
  exploration_noise: 0.2           # Noise Scale Factor
  relabel_fraction: 0.0
  checkpoint_minutes: 10.0
  save_buffer: true
  log_every_steps: 5000
  torch_threads: 1
