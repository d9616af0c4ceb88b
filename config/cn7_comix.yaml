# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# COMIX baseline: the MLP utility [obs, one-hot id, action] with the QMIX mixer.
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
  algorithm: comix
  t_max: 500000
