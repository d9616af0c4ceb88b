# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# IDDPG baseline: deterministic MLP actor, per-agent critics Q_i(o_i, a_i) on the team reward,
# no mixer.
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: mlp
learner:
  algorithm: iddpg
  t_max: 500000
