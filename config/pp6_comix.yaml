# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# COMIX baseline: the MLP utility [obs, one-hot id, action] with the QMIX mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: comix
  t_max: 500000
