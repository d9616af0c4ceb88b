# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# FACMAC baseline: deterministic MLP actor (tanh, one-hot id), per-agent critics [obs, action]
# mixed by QMIX with one-layer hypernetworks; the actor gradient flows through the mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 7
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: facmac
  t_max: 500000
