# Cooperative navigation with 3 agents and 3 landmarks (Table 1 row cn3): the authors' reward,
# MADDPG baseline: deterministic MLP actor, one centralised critic on [state, all actions];
# agent i's actor loss keeps the buffer's actions of the others.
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
  algorithm: maddpg
  t_max: 500000
