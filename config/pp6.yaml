# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: random    # as the authors ran it: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps (the authors' runs: 300k-500k, up to 2M)
