# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# PI-only ablation (paper Fig. 5): COMIX with the HPN utility (permutation invariance, no
# rotation invariance), QMIX mixer, CEM.
seed: 0
sim:
  scenario: navigation
  num_agents: 5
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: hpn
learner:
  algorithm: comix
  t_max: 500000
