# Cooperative navigation with 3 agents and 3 landmarks (Table 1 row cn3): the authors' reward,
# FACMAC baseline: deterministic MLP actor (tanh, one-hot id), per-agent critics [obs, action]
# mixed by QMIX with one-layer hypernetworks; the actor gradient flows through the mixer.
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: facmac
  t_max: 500000
