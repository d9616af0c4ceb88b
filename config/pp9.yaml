# Predator-prey: 9 learning predators, 3 scripted prey, 6 obstacles (Table 1 row pp9 where present).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 9
  num_prey: 3
  num_obstacles: 6
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: random    # as the authors ran it: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps (the authors' runs: 300k-500k, up to 2M)
