# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# IDDPG baseline: deterministic MLP actor, per-agent critics Q_i(o_i, a_i) on the team reward,
# no mixer.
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
  algorithm: iddpg
  t_max: 500000
