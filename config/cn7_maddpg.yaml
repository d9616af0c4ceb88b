# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# MADDPG baseline: deterministic MLP actor, one centralised critic on [state, all actions];
# agent i's actor loss keeps the buffer's actions of the others.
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
  algorithm: maddpg
  t_max: 500000
