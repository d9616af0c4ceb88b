# Predator-prey: 20 learning predators, 7 scripted prey, 13 obstacles, the COVDN baseline beside
# pp20.yaml: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 20
  num_prey: 7
  num_obstacles: 13
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
