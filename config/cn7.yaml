# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# no obstacles, world-axis observations.
seed: 0
sim:
  scenario: navigation
  num_agents: 7
  num_obstacles: 0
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
