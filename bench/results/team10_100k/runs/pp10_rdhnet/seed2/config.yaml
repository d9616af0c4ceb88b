seed: 2
sim:
  scenario: predator_prey
  num_agents: 10
  num_prey: 3
  num_obstacles: 7
  episode_limit: 25
  frame: world
  rotate_world: false
  physics:
    dt: 0.10000000000000001
    damping: 0.25
    contact_force: 100
    contact_margin: 0.001
policy:
  network: rdhnet
  references: nearest
  num_references: 3
  static_velocity: zero
  static_velocity_scale: 1
  authors_compat: false
  fold_head: true
  cem:
    samples: 64
    elites: 6
    iterations: 2
    init_std: 1
    explore_std: 0.10000000000000001
    squash: box
    frame: axes
learner:
  algorithm: comix
  batch_size: 32
  buffer_size: 5000
  lr: 0.01
  adam_eps: 0.01
  gamma: 0.84999999999999998
  grad_clip: 0.5
  target_update: soft
  tau: 0.001
  target_update_interval: 200
  mixer_embed: 64
  fused_targets: true
  critic_lr: 0.01
  critic: mlp
  action_reg: 0.001
  t_max: 100000
  eval_interval: 2000
  eval_episodes: 10
  checkpoint_interval: 20000
  threads: 1
runtime:
  namespace: ""
  step_timeout_ms: 1000
  weights_interval: 1
  max_episode_lag: 1
  ros_graph: true
  step_hz: 0
