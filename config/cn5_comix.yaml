# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# COMIX baseline: the MLP utility [obs, one-hot id, action] with the QMIX mixer.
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
  algorithm: comix
  t_max: 500000
