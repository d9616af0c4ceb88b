# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# MADDPG baseline: deterministic MLP actor, one centralised critic on [state, all actions];
# agent i's actor loss keeps the buffer's actions of the others.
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
  algorithm: maddpg
  t_max: 500000
