# Cooperative navigation with 3 agents, 3 landmarks and 2 immovable obstacles (radius 0.2): the
# paper's text mentions obstacles, the authors' code has none (see cn3.yaml for the comparable task).
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 2
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: random    # as the authors ran it: 3 random reference entities per forward call
  num_references: 3
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps (the authors' runs: 300k-500k, up to 2M)
