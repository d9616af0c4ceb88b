# Predator-prey: 15 learning predators, 5 scripted prey, 10 obstacles, the COVDN baseline beside
# pp15.yaml: the MLP utility with the sum (VDN) mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 15
  num_prey: 5
  num_obstacles: 10
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: covdn
  t_max: 500000
