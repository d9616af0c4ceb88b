# Predator-prey: 10 learning predators, 3 scripted prey, 7 obstacles, the COVDN baseline beside
# pp10.yaml: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 10
  num_prey: 3
  num_obstacles: 7
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
