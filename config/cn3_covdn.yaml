# Cooperative navigation with 3 agents and 3 landmarks (Table 1 row cn3): the authors' reward,
# COVDN baseline: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
