# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# COVDN baseline: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 5
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
