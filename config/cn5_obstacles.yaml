# Cooperative navigation with 5 agents, 5 landmarks and 3 immovable obstacles (radius 0.2): the
# paper's text mentions obstacles, the authors' code has none (see cn5.yaml for the comparable task).
seed: 0
sim:
  scenario: navigation
  num_agents: 5
  num_obstacles: 3
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: random    # as the authors ran it: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps (the authors' runs: 300k-500k, up to 2M)
