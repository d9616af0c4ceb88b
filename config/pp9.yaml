# Predator-prey: 9 learning predators, 3 scripted prey, 6 obstacles (Table 1 row pp9 where present).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 9
  num_prey: 3
  num_obstacles: 6
  episode_limit: 25
  frame: world
