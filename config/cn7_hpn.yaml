# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# PI-only ablation (paper Fig. 5): COMIX with the HPN utility (permutation invariance, no
# rotation invariance), QMIX mixer, CEM.
seed: 0
sim:
  scenario: navigation
  num_agents: 7
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: hpn
learner:
  algorithm: comix
  t_max: 500000
