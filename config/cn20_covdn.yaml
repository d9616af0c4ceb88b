# Cooperative navigation with 20 agents and 20 landmarks, the COVDN baseline beside cn20.yaml:
# the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 20
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
