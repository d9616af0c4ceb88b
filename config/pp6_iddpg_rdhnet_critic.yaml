# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# IDDPG with RDHNet as its actor and as its per-agent critic: the actor as in pp6_iddpg_rdhnet.yaml,
# the critic Q_i(o_i, a_i) RDHNet's invariant utility (the one COMIX maximises by CEM), on
# the same inputs: every network of the learner is rotation invariant (IDDPG has no mixer).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in pp6.yaml)
  references: random    # as the task's RDHNet utility: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: iddpg
  critic: rdhnet        # RDHNet's utility as the critic
  t_max: 500000
