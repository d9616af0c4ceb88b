# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# COVDN baseline: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 7
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
