# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# FACMAC baseline: deterministic MLP actor (tanh, one-hot id), per-agent critics [obs, action]
# mixed by QMIX with one-layer hypernetworks; the actor gradient flows through the mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 5
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: facmac
  t_max: 500000
