# Predator-prey: 3 learning predators, 1 scripted prey, 2 obstacles (Table 1 row pp3 where present).
# IDDPG baseline: deterministic MLP actor, per-agent critics Q_i(o_i, a_i) on the team reward,
# no mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 3
  num_prey: 1
  num_obstacles: 2
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: iddpg
  t_max: 500000
