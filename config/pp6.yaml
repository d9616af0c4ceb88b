# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
