# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# IDDPG baseline: deterministic MLP actor, per-agent critics Q_i(o_i, a_i) on the team reward,
# no mixer.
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
  algorithm: iddpg
  t_max: 500000
