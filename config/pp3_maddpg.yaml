# Predator-prey: 3 learning predators, 1 scripted prey, 2 obstacles (Table 1 row pp3 where present).
# MADDPG baseline: deterministic MLP actor, one centralised critic on [state, all actions];
# agent i's actor loss keeps the buffer's actions of the others.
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
  algorithm: maddpg
  t_max: 500000
