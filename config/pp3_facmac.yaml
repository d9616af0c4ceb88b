# Predator-prey: 3 learning predators, 1 scripted prey, 2 obstacles (Table 1 row pp3 where present).
# FACMAC baseline: deterministic MLP actor (tanh, one-hot id), per-agent critics [obs, action]
# mixed by QMIX with one-layer hypernetworks; the actor gradient flows through the mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 3
  num_prey: 1
  num_obstacles: 2
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: facmac
  t_max: 500000
