# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# PI-only ablation (paper Fig. 5): COMIX with the HPN utility (permutation invariance, no
# rotation invariance), QMIX mixer, CEM.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: hpn
learner:
  algorithm: comix
  t_max: 500000
