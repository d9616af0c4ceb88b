# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# FACMAC baseline: deterministic MLP actor (tanh, one-hot id), per-agent critics [obs, action]
# mixed by QMIX with one-layer hypernetworks; the actor gradient flows through the mixer.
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
  algorithm: facmac
  t_max: 500000
