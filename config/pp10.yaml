# Predator-prey: 10 learning predators, 3 scripted prey, 7 obstacles (a team past the paper's 6,
# in pp3's proportions, rounded). RDHNet with the 3 nearest entities as references, so that its
# cost grows linearly with the team (bench/RESULTS.md, team size).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 10
  num_prey: 3
  num_obstacles: 7
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: nearest   # the 3 nearest entities
  num_references: 3
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps
