# Cooperative navigation with 10 agents and 10 landmarks, the COVDN baseline beside cn10.yaml:
# the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 10
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
