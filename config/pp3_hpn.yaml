# Predator-prey: 3 learning predators, 1 scripted prey, 2 obstacles (Table 1 row pp3 where present).
# PI-only ablation (paper Fig. 5): COMIX with the HPN utility (permutation invariance, no
# rotation invariance), QMIX mixer, CEM.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 3
  num_prey: 1
  num_obstacles: 2
  episode_limit: 25
  frame: world
policy:
  network: hpn
learner:
  algorithm: comix
  t_max: 500000
